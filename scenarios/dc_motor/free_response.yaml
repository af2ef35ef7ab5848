# Seed case 3, DC motor: the free response of the plant alone from an initial state
# (c = 0.1 A, w = 10 rad/s, v = 0): x(t) = exp(A t) x0, a combination of the modes
# -767.86 +- 812.65j (omega_n 1118 rad/s, damping 0.687) that the initial state excites.
name: dc_motor_free_response
description: DC motor alone, free response from c = 0.1 A, w = 10 rad/s with v = 0
duration: 0.02           # s: the modes decay by 2e-7
log_period: 1.0e-5       # s
solver:
  rtol: 1.0e-10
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
  output: rotor.w                 # speed [rad/s]
  initial_state: {motor.i: 0.1, rotor.theta: 0.0, rotor.w: 10.0}

setpoint: 0.0            # v = 0: the plant left to itself
