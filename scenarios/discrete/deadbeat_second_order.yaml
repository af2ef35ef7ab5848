# Seed case 2, deadbeat control of y(k) - y(k-1) + 0.09 y(k-2) = u(k-2),
# P(z) = 1/(z^2 - z + 0.09) (poles 0.9 and 0.1, two samples of delay). Causality decides:
#   y(k) = r(k-2), W = 1/z^2: C(z) = (z^2 - z + 0.09)/(z^2 - 1), y = 0, 0, 1, 1, ...;
#   y(k) = r(k-1), W = 1/z: impossible, C would need future errors. Try it with
#   cosim run deadbeat_second_order.yaml --set controller.closed_loop.num.0=1 \
#     --set controller.closed_loop.num.1=0          (W = z / z^2 = 1/z: exit 2, the reason)
name: discrete_deadbeat_second_order
description: deadbeat control of 1/(z^2 - z + 0.09), y(k) = r(k-2)
duration: 20             # samples, k = 0..20

plant:
  discrete:
    difference_equation:
      form: delay
      y: [1, -1, 0.09]   # y(k) - y(k-1) + 0.09 y(k-2)
      u: [0, 0, 1]       # = u(k-2)

controller:
  type: deadbeat
  closed_loop: {num: [0, 1], den: [1, 0, 0]}  # W(z) = (0 z + 1) / z^2: y(k) = r(k-2)

setpoint: {type: step, value: 1.0}

specs:
  - {metric: steady_state_error, max: 1.0e-9}
