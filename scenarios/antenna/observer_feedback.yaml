# Seed case 1, antenna elevation: the seed's pole-placement design (closed-loop poles 0.35,
# 0.45, 0.65 at T = 0.1 s, K = [171.6021, 15.1769, 0.1630] as pole_placement.yaml finds)
# acting on the estimates of a discrete observer that reads the angle alone, as on hardware
# with only an encoder: no tachometer for w, no measurement of the converter's voltage u.
# The observer runs on the same exact ZOH model; its poles (the decay of the estimation
# error) are placed faster than the loop's. By the separation principle the closed loop's
# poles are the loop's and the observer's together.
#
# The antenna starts at 0.2 rad where the observer believes 0 (initial_estimate): the
# estimation error decays as 0.1^k to 0.2^k, and the response joins the one full-state
# feedback gives from the same start (pole_placement.yaml with rotor.theta: 0.2). With an
# initial estimate equal to the true start the two runs are the same at every sample
# (tests/scenarios/antenna_design_test.cpp).
name: antenna_observer_feedback
description: antenna elevation, the seed's pole placement on observer estimates from the angle alone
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
  output: rotor.theta    # the one measurement: the observer reads it through the sensor
  initial_state: {rotor.theta: 0.2, rotor.w: 0.0, converter.u: 0.0}

controller:
  type: state_feedback
  period: 0.1            # s
  states: [rotor.theta, rotor.w, converter.u]   # K's order; the observer estimates them all
  poles: [0.35, 0.45, 0.65]
  kr: auto               # unit DC gain from r to theta
  observer:
    form: current        # x_hat(k) from y(k) (or predictive: from y(k-1))
    poles: [0.1, 0.15, 0.2]     # z-plane poles of the estimation error; or poles_s, or L
    initial_estimate: {rotor.theta: 0.0}   # what it assumes at the start; others 0

setpoint: {type: step, value: 1.0}     # rad

specs:
  - {metric: settling_time_5, max: 1.1}     # s: as full-state feedback
  - {metric: overshoot_pct, max: 1.0}       # %
