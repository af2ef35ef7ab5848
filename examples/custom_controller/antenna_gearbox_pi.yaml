# The seed's antenna elevation loop with the example's own types: the controller is a
# `pi_feedforward` and a `gearbox` sits between the motor and the rotor. With n = 1,
# eta = 1 and kff = 0 it is antenna_builtin_pid.yaml (built-in types only), which main.cpp
# checks trace against trace.
#
# One change from the seed plant, in both files: the motor has L = 3 mH instead of 0.
# With L = 0 the dc_motor has direct feedthrough (i = (v - k w)/R), and so has the gearbox;
# the motor reads the gearbox's w_in and the gearbox reads the motor's torque, and since
# cosim judges feedthrough per component (not per output: w_in does not depend on
# torque_in) it refuses the pair as an algebraic loop. L > 0 makes the current a state and
# breaks the cycle; L/R = 10 ms is fast next to the converter's 0.1 s and the 0.05 s period.
name: antenna_gearbox_pi
description: antenna elevation, custom PI with set-point feed-forward, through a custom gearbox
duration: 6.0            # s
log_period: 0.005        # s; the trace also has a row at every controller tick
solver: {method: bdf, rtol: 1.0e-8, atol: 1.0e-10}

plant:
  components:
    converter: {type: converter, tau: 0.1}
    motor: {type: dc_motor, R: 0.30, L: 0.003, k: 1.20}
    gearbox: {type: gearbox, n: 1.0, eta: 1.0}          # the identity
    rotor: {type: rotor, J: 20.0, b: 240.0}             # the seed's, seen through n = 1
  connections:
    - converter.u -> motor.v
    - motor.torque -> gearbox.torque_in
    - gearbox.torque_out -> rotor.torque
    - rotor.w -> gearbox.w_out
    - gearbox.w_in -> motor.w            # back-emf, at the motor-side speed
  inputs:
    v: converter.v
    tau_load: rotor.tau_load
  output: rotor.theta

controller:
  type: pi_feedforward
  period: 0.05           # s
  command: v
  Kp: 100.0              # V/rad
  Ki: 20.0               # V/(rad s)
  kff: 0.0               # V/rad

setpoint: {type: step, value: 1.0}     # rad
