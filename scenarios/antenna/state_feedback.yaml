# Seed case 1, antenna elevation, design 1: state feedback u = -K x + kr r at T = 0.1 s
# with the seed's gains (closed-loop discrete poles 0.35, 0.45, 0.65 on the ZOH model).
# x = [theta, w, u]; kr = K1 gives zero steady-state error for a step (the plant has an
# integrator). Spec: 5% settling time near 1 s.
name: antenna_state_feedback
description: antenna elevation, state feedback with the seed's gains at T = 0.1 s
duration: 5.0            # s
log_period: 0.001        # s; the trace also has a row at every controller tick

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
  offset: 0.0            # s, first tick
  command: v             # the plant input the zero-order hold drives
  states: [rotor.theta, rotor.w, converter.u]
  K: [171.6021, 15.1769, 0.1630]
  kr: 171.6021

setpoint: {type: step, value: 1.0}     # rad

disturbances:
  inputs:
    tau_load: 0.0        # N m
  sensor_noise: {std: 0.0, seed: 1}

specs:
  - {metric: settling_time_5, max: 1.1}     # s
  - {metric: overshoot_pct, max: 1.0}       # %
  - {metric: steady_state_error, max: 1.0e-4}
