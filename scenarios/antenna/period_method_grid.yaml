# Seed case 1's lead compensator C(s) = 2000 (s + 10) / (s + 80) (lead_discretization.yaml)
# discretized by every method that takes no parameter of its own (impulse invariance does
# not apply: C(s) has a direct feedthrough; prewarp needs its frequency) at 10 sample
# periods from 0.01 to 0.2 s: 60 runs on the
# antenna, each judged by its overshoot and steady-state error and by its closed-loop
# poles. Where the digital loop loses stability (forward Euler first: unstable already at
# the seed's T = 0.1 s) is the stability boundary, which `cosim sweep --plot` draws as the
# pass/fail scatter over method and period (docs/sweeps.md).
name: antenna_period_method_grid
description: antenna lead compensator, every discretization method x 10 sample periods from 0.01 to 0.2 s
duration: 5.0            # s
log_period: 0.01         # s; the trace also has a row at every controller tick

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
  period: 0.1            # s: the grid below sets it
  zeros: [-10.0]         # rad/s
  poles: [-80.0]         # rad/s
  gain: 2000.0           # Kc
  discretize: {method: tustin}   # the grid below sets it

setpoint: {type: step, value: 1.0}     # rad

specs:
  - {metric: overshoot_pct, max: 25.0}     # %
  - {metric: steady_state_error, max: 1.0e-3}

sweep:
  grid:
    controller.discretize.method: [zoh, foh, tustin, forward_euler, backward_euler, matched]
    controller.period: {from: 0.01, to: 0.2, count: 10}   # s
