# Seed case 1, antenna elevation: a 1 V step into the power converter, no controller.
# The plant has an integrator (P(s) = 2 / (s (s + 10) (s + 12.24))), so the elevation
# ramps: it is not BIBO stable. Without a controller the set-point drives the first
# plant input (v) directly.
name: antenna_open_loop_step
description: 1 V step into the converter of the antenna elevation plant, open loop
duration: 3.0            # s
log_period: 0.01         # s
solver:
  method: auto           # auto (default): exact for this linear plant; cvode, bdf, adams, exact
  rtol: 1.0e-8
  atol: 1.0e-10

plant:
  components:
    converter: {type: converter, tau: 0.1}                # tau du/dt + u = v   [s]
    motor: {type: dc_motor, R: 0.30, L: 0.0, k: 1.20}     # ohm, H, N m/A; L = 0: i algebraic
    rotor: {type: rotor, J: 20.0, b: 240.0}               # kg m^2, N m s/rad
  connections:
    - converter.u -> motor.v
    - motor.torque -> rotor.torque
    - rotor.w -> motor.w          # back-emf
  inputs:
    v: converter.v                # converter input voltage [V]
    tau_load: rotor.tau_load      # load torque [N m]
  output: rotor.theta             # elevation [rad]

setpoint: {type: step, value: 1.0, time: 0.0}   # V, applied to v
