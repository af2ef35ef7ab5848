# Seed case 3, DC motor speed loop, spec e3: the tachometer's error above 3.2 kHz,
#   nu(t) = 10 / (v1 + v2 + v3) (v1 sin(2e4 t) + v2 cos(3.5e4 t) + v3 sin(1e5 t + pi/4)),
#   v = [0.45465, 0.27236, 0.42318],
# must move the speed by less than 1 rad/s. The analog baseline sees nu(t) as the
# continuous signal it is, so the speed's deviation is -T(s) nu: a periodic signal of
# period 2 pi / 5000 s once the step has settled. A digital controller sees the samples
# of nu (aliased: 3.5e4 and 1e5 rad/s lie above the Nyquist frequency 31416 rad/s at
# T = 1e-4 s); `cosim compare` shows it beside the baseline.
name: dc_motor_sensor_noise
description: DC motor speed loop, analog baseline, the seed's three-sine tachometer noise
duration: 0.06           # s: the step's slow mode (-173 rad/s) is below 1e-3 rad/s after 45 ms
log_period: 2.0e-6       # s: 0.04 rad at 2e4 rad/s, so the peak is sampled within ~1e-4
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
  sensor_noise:
    signal:
      type: sum
      terms:    # amplitudes 10 v_i / (v1 + v2 + v3), rad/s
        - {type: sine, amplitude: 3.952825185404151, omega: 2.0e4}
        - {type: sine, amplitude: 2.367956598475035, omega: 3.5e4, phase_deg: 90.0}   # cos
        - {type: sine, amplitude: 3.679218216120815, omega: 1.0e5, phase_deg: 45.0}

specs:
  - {metric: noise_peak, after: 0.045, max: 1.0}   # rad/s, once the step has settled

compare:
  controller.discretize: [tustin]
  controller.period: [1.0e-4, 5.0e-5, 2.0e-5]
