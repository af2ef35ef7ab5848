# Two thermal zones sharing a wall, each with its own heater and its own PI loop at its own
# rate: a plant with two inputs driven by two controllers, each following its own
# set-point (docs/scenario-format.md "Several controllers"). Temperatures are above the
# ambient [K], heat flows in kW; zone i stores C_i dT_i/dt = q_i - T_i / R_i - (T_i - T_j) / R_12
# with C_1 = 10 kJ/K, C_2 = 20 kJ/K, R_1 = R_2 = 1 K/kW and R_12 = 2 K/kW:
#   A = [[-0.15, 0.05], [0.025, -0.075]] 1/s,  B = diag(0.1, 0.05) K/kJ.
# Each PI cancels its zone's own pole (Ki / Kp = 0.15 and 0.075 1/s) and crosses over near
# 0.3 rad/s, a decade below both sample rates; the wall couples them, so zone 2's step at
# 60 s shows in zone 1 until zone 1's integral takes it out.
name: two_zone_temperature
description: two coupled thermal zones, a PI loop each (2 Hz and 1 Hz), each on its own set-point
duration: 120.0          # s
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

# Each controller drives a plant input of its own (command); the last one's reference is
# the scenario's setpoint, the other's the set-point zone2 below.
controllers:
  - name: heater2
    type: pid
    period: 1.0          # s
    reference: zone2
    feedback: rooms.T2
    command: q2
    Kp: 6.0              # kW/K: crossover Kp * 0.05 = 0.3 rad/s
    Ki: 0.45             # kW/(K s): Kp * 0.075
    discretize: tustin
  - name: heater1
    type: pid
    period: 0.5          # s
    command: q1          # reads plant.output, zone 1
    Kp: 3.0              # kW/K: crossover Kp * 0.1 = 0.3 rad/s
    Ki: 0.45             # kW/(K s): Kp * 0.15
    discretize: tustin

setpoint: {type: step, value: 5.0}                  # K, zone 1
setpoints:
  zone2: {type: step, value: 3.0, time: 60.0}       # K

specs:
  - {metric: overshoot_pct, to: 60.0, max: 5.0}                   # zone 1's step
  - {metric: disturbance_peak, after: 60.0, max: 0.5}             # K: zone 1 under zone 2's step
  - {metric: settling_time_2, loop: heater2, from: 60.0, max: 75.0}   # s: zone 2's step, within 15 s
  - {metric: phase_margin_min, loop: heater2, min: 60.0}          # deg: broken at q2, heater1 closed
