# Seed case 1, antenna elevation: tracking a sinusoidal set-point with state feedback,
# and how the tracking improves as the sample time shrinks. The closed-loop poles are
# given in the s-plane (poles_s) and mapped by z = exp(s T) at each period, so every
# variant has the speed of the T = 0.1 s design of pole_placement.yaml (z = 0.35, 0.45,
# 0.65 at T = 0.1 s: s = ln(z) / 0.1). The output has the right amplitude but lags; the
# part of the lag that the sampling adds is about the hold's omega T / 2 and shrinks with
# T. `cosim compare` runs T = 0.1, 0.05 and 0.01 s and reports phase_lag_deg for each.
name: antenna_sine_tracking
description: antenna elevation, state feedback tracking sin(t), sample-time study
duration: 19.0           # s: three periods of the set-point; the metrics fit the last half
log_period: 0.001        # s

plant:
  components:
    converter: {type: converter, tau: 0.1}
    motor: {type: dc_motor, R: 0.30, L: 0.0, k: 1.20}
    rotor: {type: rotor, J: 20.0, b: 240.0}
  connections:
    - converter.u -> motor.v
    - motor.torque -> rotor.torque
    - rotor.w -> motor.w
  inputs:
    v: converter.v
    tau_load: rotor.tau_load
  output: rotor.theta
  initial_state: {rotor.theta: 0.0, rotor.w: 0.0, converter.u: 0.0}

controller:
  type: state_feedback
  period: 0.1            # s
  states: [rotor.theta, rotor.w, converter.u]
  poles_s: [-10.498221244986778, -7.985076962177716, -4.307829160924542]  # ln(0.35, 0.45, 0.65)/0.1
  kr: auto

setpoint: {type: sine, amplitude: 1.0, omega: 1.0}   # rad, rad/s

specs:
  - {metric: amplitude_ratio, min: 0.9}
  - {metric: phase_lag_deg, max: 30.0}      # deg

compare:
  controller.period: [0.1, 0.05, 0.01]
