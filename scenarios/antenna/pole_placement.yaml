# Seed case 1, antenna elevation, design 1 done by cosim: state feedback designed by pole
# placement on the plant's exact ZOH model at T = 0.1 s, closed-loop discrete poles
# 0.35, 0.45, 0.65, and the reference gain for unit DC gain (kr = auto; for this plant,
# with its integrator, kr = K1). The seed finds K = [171.6021, 15.1769, 0.1630].
name: antenna_pole_placement
description: antenna elevation, state feedback by pole placement (0.35, 0.45, 0.65) at T = 0.1 s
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
  type: state_feedback
  period: 0.1            # s
  states: [rotor.theta, rotor.w, converter.u]
  poles: [0.35, 0.45, 0.65]   # z-plane; or poles_s: [...] in s, mapped by z = exp(s T)
  kr: auto               # unit DC gain from r to theta

setpoint: {type: step, value: 1.0}     # rad

specs:
  - {metric: settling_time_5, max: 1.1}     # s: "near 1 s"
  - {metric: overshoot_pct, max: 1.0}       # %
