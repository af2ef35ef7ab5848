# A plant with a mode that no loop around it can stabilize: the component drift,
# x' = 0.5 x, is driven by nothing and seen by nothing, so the loop from u to y is the PI
# around 2 / (s + 2) alone, whose poles are well inside the unit circle, while x grows from
# its 1e-3 as 1e-3 e^(0.5 t) whatever the controller does. The verdict must say UNSTABLE, naming the
# mode at z = e^(0.5 T) (tests/scenarios/hidden_mode_test.cpp).
name: hidden_growing_mode
description: a PI loop around a plant with a growing mode the loop can neither move nor see
duration: 4.0            # s
log_period: 0.05         # s

plant:
  components:
    lag: {type: transfer_function, num: [2.0], den: [1.0, 2.0]}   # 2 / (s + 2)
    drift:               # x' = 0.5 x + w [1/s], beside the loop
      type: state_space
      A: [[0.5]]
      B: [[1.0]]
      C: [[1.0]]
      states: [x]
      inputs: [w]
      outputs: [y]
  inputs:
    u: lag.u
    w: drift.w           # no signal: 0
  output: lag.y
  initial_state: {drift.x: 1.0e-3}

controller:
  type: pid
  period: 0.05           # s
  command: u
  Kp: 1.0
  Ki: 2.0                # 1/s: cancels the pole at s = -2
  discretize: tustin

setpoint: {type: step, value: 1.0}
