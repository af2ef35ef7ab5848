# antenna_gearbox_pi.yaml with built-in types only: no gearbox (n = 1, eta = 1 is the
# identity, so the motor drives the rotor directly) and the built-in `pid` with Kd = 0, no
# limits and backward Euler, which is the pi_feedforward with kff = 0. main.cpp runs both
# and checks that the traces agree. Keep the two files in step.
name: antenna_builtin_pid
description: antenna elevation, built-in PI (backward Euler), the reference of antenna_gearbox_pi
duration: 6.0            # s
log_period: 0.005        # s
solver: {method: bdf, rtol: 1.0e-8, atol: 1.0e-10}

plant:
  components:
    converter: {type: converter, tau: 0.1}
    motor: {type: dc_motor, R: 0.30, L: 0.003, k: 1.20}   # L > 0: see antenna_gearbox_pi.yaml
    rotor: {type: rotor, J: 20.0, b: 240.0}
  connections:
    - converter.u -> motor.v
    - motor.torque -> rotor.torque
    - rotor.w -> motor.w
  inputs:
    v: converter.v
    tau_load: rotor.tau_load
  output: rotor.theta

controller:
  type: pid
  period: 0.05           # s
  command: v
  Kp: 100.0              # V/rad
  Ki: 20.0               # V/(rad s)
  discretize: backward_euler

setpoint: {type: step, value: 1.0}     # rad
