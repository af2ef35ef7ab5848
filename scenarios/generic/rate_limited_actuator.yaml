# pid_second_order.yaml with an actuator that cannot move faster than 20 units per
# second: the PID's command passes through a `rate_limiter` (Td 1 ms, a tenth of the
# period) before it reaches G(s) = 100 / (s^2 + 4 s + 100). The derivative kick of the
# step (8.6) is cut to a ramp, so the damping it brings comes late and the integral keeps
# counting while the actuator lags: the unit step overshoots about 18% (0.8% without the
# limit) and settles into 2% in about 0.57 s. The limiter's lag of Td is in the linear
# model that `cosim analyze` shows (the pole at -1000); the run is on CVODE.
name: generic_rate_limited_actuator
description: pid_second_order.yaml with the PID command rate limited to 20 per s before the plant, unit step
duration: 3.0            # s
log_period: 0.001        # s; the trace also has a row at every controller tick

plant:
  components:
    actuator: {type: rate_limiter, rising: 20.0, Td: 0.001}   # per s, s
    plant: {type: transfer_function, num: [100.0], den: [1.0, 4.0, 100.0]}
  connections:
    - actuator.y -> plant.u
  inputs:
    u: actuator.u
  output: plant.y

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
  - {metric: overshoot_pct, max: 25.0}      # %
  - {metric: settling_time_2, max: 0.8}     # s
  - {metric: steady_state_error, max: 1.0e-3}
  - {metric: steady_state_error, min: -1.0e-3}
