# Seed case 3, DC motor speed loop, spec e2: a load torque tau_r = 0.01 sin(2 pi t) N m
# (T = 10 mN m at omega_r = 2 pi rad/s) must move the speed by no more than +-1 rad/s.
# The analog baseline; the steady-state speed deviation is |S Gtau| T at 1 Hz (S the
# loop's sensitivity 1 / (1 + C Gv)), measured after the set-point step has settled.
name: dc_motor_load_disturbance
description: DC motor speed loop, analog baseline, 10 mN m 1 Hz load torque on a 10 rad/s step
duration: 3.0            # s: three periods of the load after the first second
log_period: 1.0e-3       # s: the 1 Hz peak is sampled within 5e-6 of its value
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
  discretize: none

setpoint: {type: step, value: 10.0}   # rad/s

disturbances:
  inputs:
    tau_load: {type: sine, amplitude: 0.01, frequency_hz: 1.0}   # N m

specs:
  - {metric: disturbance_peak, after: 1.0, max: 1.0}   # rad/s, once the step has settled

compare:
  controller.discretize: [tustin]
  controller.period: [1.0e-4, 5.0e-5]
