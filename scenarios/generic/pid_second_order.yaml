# A plant that is only a transfer function: G(s) = 100 / (s^2 + 4 s + 100), a lightly
# damped second-order system (wn = 10 rad/s, zeta = 0.2: alone it overshoots 53% on a
# step), written as a `transfer_function` component, under a digital PID at T = 0.01 s
# (backward Euler). The derivative part adds the damping the plant lacks: the dominant
# closed-loop poles are z = 0.926 +- 0.073j (s = -7.4 +- 7.9j, zeta 0.69), with two real
# ones at z = 0.84 and 0.72. The unit step overshoots about 0.8% and settles into 2% in
# about 0.55 s; the integral removes the steady-state error that Kp alone would leave
# (1 / (1 + Kp) of the step, the plant's DC gain being 1).
name: generic_pid_second_order
description: 100/(s^2+4s+100) as a transfer_function component under a digital PID at T = 0.01 s, unit step
duration: 3.0            # s, the slowest pole (z = 0.926, about 0.13 s) has long faded
log_period: 0.001        # s; the trace also has a row at every controller tick

plant:
  components:
    plant: {type: transfer_function, num: [100.0], den: [1.0, 4.0, 100.0]}
  inputs:
    u: plant.u
  output: plant.y
  initial_state: {plant.x1: 0.0, plant.x2: 0.0}   # x2 = y / 100, x1 = dx2/dt

controller:
  type: pid
  period: 0.01           # s
  command: u
  Kp: 1.0
  Ki: 10.0               # 1/s
  Kd: 0.15               # s
  Tf: 0.01               # s, derivative filter
  discretize: backward_euler

setpoint: {type: step, value: 1.0}

specs:
  - {metric: overshoot_pct, max: 5.0}       # %
  - {metric: settling_time_2, max: 0.8}     # s
  - {metric: steady_state_error, max: 1.0e-3}
  - {metric: steady_state_error, min: -1.0e-3}
  - {metric: max_abs_u, max: 10.0}          # the derivative kick Kd / Tf = 15 is filtered to 8.6
