# Seed case 1, antenna elevation: a PID at T = 0.05 s whose command is limited to the
# amplifier's +-100 V, with clamping anti-windup (the integral is held on a tick where the
# command is saturated and integrating would drive it further in). The 1 rad step
# saturates the command during the first part of the rise; because the integral did not
# wind up meanwhile, the overshoot stays near 7% and the 5% settling time near 2.3 s.
# Without the PID's limits (--set controller.u_min=-1e9 --set controller.u_max=1e9) the
# amplifier still saturates, the integral winds up, and the same gains overshoot about 22%
# and settle in about 3.9 s, failing the specs. Ki is there for load torques (the plant's
# own integrator already gives zero steady-state error for a step).
name: antenna_pid_limited
description: antenna elevation, PID at T = 0.05 s with +-100 V limits and clamping anti-windup
duration: 8.0            # s, long enough for the integral's slow mode (z = 0.968, about 1.5 s) to fade
log_period: 0.001        # s; the trace also has a row at every controller tick

plant:
  components:
    converter: {type: converter, tau: 0.1, v_min: -100, v_max: 100}   # V, the amplifier saturates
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
  type: pid
  period: 0.05           # s
  command: v
  Kp: 200.0              # V/rad
  Ki: 100.0              # V/(rad s)
  Kd: 20.0               # V s/rad
  Tf: 0.01               # s, derivative filter
  u_min: -100.0          # V
  u_max: 100.0           # V
  discretize: backward_euler

setpoint: {type: step, value: 1.0}     # rad

disturbances:
  inputs:
    tau_load: 0.0        # N m
  sensor_noise: {std: 0.0, seed: 1}

specs:
  - {metric: settling_time_5, max: 2.6}     # s
  - {metric: overshoot_pct, max: 10.0}      # %
  - {metric: steady_state_error, max: 3.0e-3}    # rad, at the end time
  - {metric: steady_state_error, min: -3.0e-3}
  - {metric: max_abs_u, max: 100.0}         # V
