# Seed case 2, deadbeat control of y(k) - 0.9 y(k-1) = u(k-1), P(z) = 1/(z - 0.9), in unity
# feedback. The controller is designed from the closed loop wanted, C = W / (P (1 - W)):
#   W = 1/z     gives C(z) = (z - 0.9)/(z - 1) and y(k) = r(k-1): exact in one sample;
#   W = 0.9/z   gives C(z) = 0.9 and y(k) = 0.9 r(k-1) (the seed's first controller).
# `cosim compare` runs both (the gain of W: closed_loop.num.0).
name: discrete_deadbeat_first_order
description: deadbeat control of 1/(z - 0.9) at T = 0.1 s
duration: 2.0            # s, k = 0..20

plant:
  discrete:
    period: 0.1          # s: the trace has t = k T and the sample index k
    difference_equation:
      form: delay        # a_0 y(k) + a_1 y(k-1) + ... = b_0 u(k) + b_1 u(k-1) + ...
      y: [1, -0.9]       # y(k) - 0.9 y(k-1)
      u: [0, 1]          # = u(k-1)

controller:
  type: deadbeat
  closed_loop: {num: [1.0], den: [1, 0]}   # W(z) = 1/z: y(k) = r(k-1)

setpoint: {type: step, value: 1.0}

specs:
  - {metric: settling_time_2, max: 0.1}    # s: one sample
  - {metric: steady_state_error, max: 1.0e-9}

compare:
  controller.closed_loop.num.0: [0.9, 1.0]
