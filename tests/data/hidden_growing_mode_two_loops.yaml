# hidden_growing_mode.yaml's plant with a second loop beside the first, at its own rate
# (lag2 at 0.1 s, lag at 0.05 s): the loops are analysed lifted over their common period,
# 0.1 s, and the component drift, x' = 0.5 x, is still one neither loop can move or see.
# The verdict must name the mode at z = e^(0.5 * 0.1) (tests/scenarios/hidden_mode_test.cpp).
name: hidden_growing_mode_two_loops
description: two PI loops at their own rates beside a growing mode neither can move or see
duration: 4.0            # s
log_period: 0.05         # s

plant:
  components:
    lag: {type: transfer_function, num: [2.0], den: [1.0, 2.0]}    # 2 / (s + 2)
    lag2: {type: transfer_function, num: [1.0], den: [1.0, 1.0]}   # 1 / (s + 1)
    drift:               # x' = 0.5 x + w [1/s], beside the loops
      type: state_space
      A: [[0.5]]
      B: [[1.0]]
      C: [[1.0]]
      states: [x]
      inputs: [w]
      outputs: [y]
  inputs:
    u: lag.u
    u2: lag2.u
    w: drift.w           # no signal: 0
  output: lag.y
  initial_state: {drift.x: 1.0e-3}

controllers:
  - name: second
    type: pid
    period: 0.1          # s
    reference: r2
    feedback: lag2.y
    command: u2
    Kp: 1.0
    Ki: 1.0              # 1/s
    discretize: tustin
  - name: first
    type: pid
    period: 0.05         # s
    command: u
    Kp: 1.0
    Ki: 2.0              # 1/s
    discretize: tustin

setpoint: {type: step, value: 1.0}
setpoints:
  r2: {type: step, value: 0.5}
