# Seed case 1, antenna elevation, design 2: the lead controller
#   C(s) = Kc (s + 10) / (s + 80)
# designed in continuous time (its zero cancels the plant pole at -10) and discretized at
# T = 0.1 s. The seed writes the gain as "8 kc" so that kc is the low-frequency gain;
# this file states the gain of C(s) itself: Kc = 2000 (low-frequency gain 250).
# `cosim compare` runs forward Euler (the seed finds the loop unstable), backward Euler
# and Tustin (stable, close to each other) and the analog baseline (discretize: none).
name: antenna_lead_discretization
description: antenna elevation, lead controller 2000 (s + 10)/(s + 80) discretized at T = 0.1 s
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
  period: 0.1            # s
  zeros: [-10.0]         # rad/s
  poles: [-80.0]         # rad/s
  gain: 2000.0           # Kc
  discretize: {method: tustin}   # zoh, foh, impulse, tustin, prewarp, forward_euler,
                                 # backward_euler, matched, or none (analog baseline)

setpoint: {type: step, value: 1.0}     # rad

specs:
  - {metric: overshoot_pct, max: 25.0}     # %
  - {metric: steady_state_error, max: 1.0e-3}

compare:
  controller.discretize.method: [forward_euler, backward_euler, tustin, none]
