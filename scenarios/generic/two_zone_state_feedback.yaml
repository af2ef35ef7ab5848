# The two thermal zones of two_zone_temperature.yaml under one controller with two
# commands: state feedback q = -K T + kr r from both zone temperatures, sampled at 2 Hz,
# both heaters written at each tick (docs/scenario-format.md, "commands").
#   A = [[-0.15, 0.05], [0.025, -0.075]] 1/s,  B = diag(0.1, 0.05) K/kJ.
# K = B^-1 (A + 0.5 I) makes A - B K = -0.5 I: both zones' poles at -0.5 1/s, and the wall's
# coupling cancelled. kr = 0.5 B^-1 [1, 1] brings both zones to the set-point at rest
# (A T + B (kr r - K T) = 0 at T = (r, r)); the ZOH model keeps that rest, so the sampled
# loop has no steady-state error either.
name: two_zone_state_feedback
description: two coupled thermal zones, both heaters from one state feedback at 2 Hz, one set-point
duration: 30.0           # s
log_period: 0.5          # s

plant:
  components:
    rooms:
      type: state_space
      A: [[-0.15, 0.05], [0.025, -0.075]]
      B: [[0.1, 0.0], [0.0, 0.05]]
      C: [[1.0, 0.0], [0.0, 1.0]]
      states: [T1, T2]
      inputs: [q1, q2]
      outputs: [T1, T2]
  inputs:
    q1: rooms.q1           # zone 1's heater [kW]
    q2: rooms.q2           # zone 2's heater [kW]
  output: rooms.T1         # zone 1's temperature [K]

controller:
  type: state_feedback
  period: 0.5              # s
  commands: [q1, q2]       # one row of K and one kr per command
  states: [rooms.T1, rooms.T2]
  K: [[3.5, 0.5], [0.5, 8.5]]   # kW/K
  kr: [5.0, 10.0]               # kW/K

setpoint: {type: step, value: 5.0}   # K above the ambient, both zones

specs:
  - {metric: overshoot_pct, max: 2.0}
  - {metric: settling_time_2, max: 10.0}          # s
  - {metric: steady_state_error, max: 1.0e-3}     # K
  - {metric: steady_state_error, min: -1.0e-3}
