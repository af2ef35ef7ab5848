# Seed case 3, DC motor speed loop: the seed's loop-shaping controller
#   C(s) = 1.363 (s^2 + 400 s + 1.04e6) / (s (s + 2700))
# run in continuous time inside the CVODE state (discretize: none): the analog baseline
# the digital designs are compared with. Plant: L dc/dt + R c + k w = v,
# J dw/dt + b w = k c - tau_r, with the seed's parameters. Specs e1: from 0 to 10 rad/s,
# inside 10 +- 0.5 within 10 ms, never above 12 rad/s, zero steady-state error.
name: dc_motor_analog_baseline
description: DC motor speed loop, seed controller run analog (discretize none), 10 rad/s step
duration: 0.05           # s: the slow poles (-173 +- 944j rad/s) decay below 1e-3 rad/s by then
log_period: 1.0e-5       # s: the peak (at 0.66 ms) is sampled within ~1e-4 of its value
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
  period: 1.0e-4         # s: unused by the analog baseline; the digital variants' period
  num: [1.363, 545.2, 1417520.0]   # 1.363 (s^2 + 400 s + 1.04e6)
  den: [1.0, 2700.0, 0.0]          # s (s + 2700)
  discretize: none

setpoint: {type: step, value: 10.0}   # rad/s

specs:
  - {metric: time_in_band, band: 0.5, max: 0.01}   # inside 10 +- 0.5 rad/s within 10 ms
  - {metric: peak, max: 12.0}                      # rad/s
  - {metric: steady_state_error, max: 1.0e-3}      # rad/s: integral action, |r - y| at
  - {metric: steady_state_error, min: -1.0e-3}     # the end below 1e-3 rad/s
  # Frequency domain, on the loop gain L = C G (a digital loop: C(z) P_zoh(z), up to pi/T):
  - {metric: loop_gain_min, below_rad_s: 6.283185307179586, min: 30.0}  # e2: dB below 2 pi rad/s
  - {metric: loop_gain_max, above_rad_s: 2.0e4, max: -20.0}             # e3: dB above 2e4 rad/s
  - {metric: phase_margin_min, min: 45.0}                               # e1: the seed's ~46 deg
