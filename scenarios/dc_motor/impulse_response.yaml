# Seed case 3, DC motor: the modes of the plant alone (no controller), as the seed's
# figures 2-c and 2-d show them. The set-point drives the first plant input, v, in open
# loop: a Dirac delta of 1 V s on v gives Gv's impulse response. Gtau's: move the impulse
# to the load torque,
#   cosim run impulse_response.yaml --set setpoint.area=0 \
#     --set disturbances.inputs.tau_load.area=1.0e-3
# An impulse jumps the state by area * B(:, input) (x(0+) = [125, 0] per V s on v) and
# CVODE restarts from there; the poles -767.86 +- 812.65j decay by 2e-7 in 20 ms.
name: dc_motor_impulse_response
description: DC motor alone, impulse responses of Gv (1 V s on v) and Gtau (on tau_load by --set)
duration: 0.02           # s
log_period: 1.0e-5       # s: 1/80 of the modes' 7.7 ms period
solver:
  rtol: 1.0e-10
  atol: 1.0e-10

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

setpoint: {type: impulse, area: 1.0, time: 0.0}        # V s on v (open loop)

disturbances:
  inputs:
    tau_load: {type: impulse, area: 0.0, time: 0.0}    # N m s: 0, nothing, unless set
