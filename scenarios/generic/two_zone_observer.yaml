# two_zone_state_feedback.yaml's two heaters under the same state feedback, but with zone 2
# unmeasured: the controller reads zone 1's temperature alone and feeds back the estimates
# of an observer on the plant's exact ZOH model with both heaters as inputs
# (docs/scenario-format.md, "commands" and "observer").
#   A = [[-0.15, 0.05], [0.025, -0.075]] 1/s,  B = diag(0.1, 0.05) K/kJ,  y = T1.
# Zone 2 shows in zone 1 only through the wall (A[1][0] = 0.025 1/s), so it is observable,
# but weakly: the observer's gain on zone 2's estimate is large (summary.json,
# controller.observer.L). By the separation principle the loop's poles are the full-state
# design's (0.760 and 0.754, eig(Ad - Bd K)) and the observer's (exp(-0.8 T), exp(-1.0 T)).
# One heater broken at a time, the margins look as wide as with every state measured (22.1
# and 21.3 dB, 75.7 and 97.2 deg), but both heaters broken together the return difference's
# least singular value is 0.117: the loop holds only gains within -0.96 to +1.08 dB or
# phases within +-6.7 deg on both at once, where full-state feedback held -5.5 to 19.2 dB
# (cosim analyze). An observer gives no guaranteed margins (Doyle, IEEE TAC 1978).
name: two_zone_observer
description: two coupled thermal zones, both heaters from state feedback on an observer of zone 1's temperature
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
  output: rooms.T1         # zone 1's temperature [K], the only one measured
  initial_state: {rooms.T1: 1.0, rooms.T2: -1.0}   # K: the observer starts from 0

controller:
  type: state_feedback
  period: 0.5              # s
  commands: [q1, q2]       # one row of K and one kr per command
  states: [rooms.T1, rooms.T2]
  K: [[3.5, 0.5], [0.5, 8.5]]   # kW/K, as in two_zone_state_feedback.yaml
  kr: [5.0, 10.0]               # kW/K
  observer:
    form: current
    poles_s: [-0.8, -1.0]       # 1/s: faster than the loop's -0.5

setpoint: {type: step, value: 5.0}   # K above the ambient, both zones

specs:
  - {metric: settling_time_2, max: 12.0}          # s
  - {metric: steady_state_error, max: 1.0e-3}     # K
  - {metric: steady_state_error, min: -1.0e-3}
  - {metric: return_difference_min, min: 0.1}     # both heaters broken at once: 0.117
