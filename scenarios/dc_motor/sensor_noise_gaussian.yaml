# Seed case 3, DC motor speed loop: seeded Gaussian tachometer noise, std 0.5 rad/s, on
# the digital loop (Tustin at T = 1e-4 s, as digital_tustin.yaml). The noise is drawn once
# per sensor tick, so the controller sees a white sequence and the speed moves by the
# discrete closed loop T(z) acting on it: at the ticks, the speed's standard deviation is
# std * sqrt(mean |T(exp(j theta))|^2 over theta in [0, pi]) (Parseval). The same seed
# gives the same run on any machine with the same standard library.
name: dc_motor_sensor_noise_gaussian
description: DC motor speed loop, Tustin at 1e-4 s, seeded Gaussian tachometer noise (std 0.5 rad/s)
duration: 0.25           # s: 2000 ticks of noise once the step has settled (by 50 ms)
log_period: 1.0e-4       # s: the ticks
solver:
  rtol: 1.0e-9
  atol: 1.0e-12

plant:
  components:
    motor: {type: dc_motor, R: 10.0, L: 8.0e-3, k: 0.05}   # ohm, H, N m/A
    rotor: {type: rotor, J: 3.5e-7, b: 1.0e-4}             # kg m^2, N m s/rad
  connections:
    - motor.torque -> rotor.torque
    - rotor.w -> motor.w          # back-emf
  inputs:
    v: motor.v                    # armature voltage [V]
    tau_load: rotor.tau_load      # load torque tau_r [N m]
  output: rotor.w                 # speed [rad/s], measured by the tachometer
  initial_state: {motor.i: 0.0, rotor.theta: 0.0, rotor.w: 0.0}

controller:
  type: continuous
  period: 1.0e-4         # s
  num: [1.363, 545.2, 1417520.0]   # 1.363 (s^2 + 400 s + 1.04e6)
  den: [1.0, 2700.0, 0.0]          # s (s + 2700)
  discretize: tustin

setpoint: {type: step, value: 10.0}   # rad/s

disturbances:
  sensor_noise: {std: 0.5, seed: 42}   # rad/s, one draw per sensor tick

specs:
  - {metric: noise_peak, after: 0.05, max: 1.0}   # rad/s, e3, once the step has settled
