# Seed case 1, antenna elevation, design 2's lead controller C(s) = 2000 (s + 10)/(s + 80)
# by Tustin at T = 0.05 s, with the three holds between the controller and the converter
# (docs/timing.md "Holds"): the zero-order hold (u = c_k over the period), the predictive
# first-order hold (u extrapolated along c_k - c_{k-1}) and the delayed triangle hold (u
# ramps from c_{k-1} to c_k). `cosim compare` runs the three beside the analog baseline;
# `cosim analyze --set controller.hold=triangle` gives the loop sampled through that hold.
name: antenna_hold_comparison
description: antenna elevation, lead controller by Tustin at T = 0.05 s through a ZOH, FOH or triangle hold
duration: 5.0            # s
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
  type: continuous
  period: 0.05           # s
  zeros: [-10.0]         # rad/s
  poles: [-80.0]         # rad/s
  gain: 2000.0           # Kc
  discretize: tustin
  hold: zoh              # zoh, foh (predictive first-order) or triangle (delayed)

setpoint: {type: step, value: 1.0}     # rad

specs:
  - {metric: overshoot_pct, max: 25.0}     # %
  - {metric: steady_state_error, max: 1.0e-3}
  - {metric: phase_margin_min, min: 30.0}  # deg, on the loop sampled through the hold

compare:
  controller.hold: [zoh, foh, triangle]
