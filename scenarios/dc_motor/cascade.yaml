# The seed's DC motor (case 3, L = 8 mH) under the cascade of a motor drive: a current
# loop at 20 kHz inside a speed loop at 2 kHz inside a position loop at 200 Hz, each a
# controller of its own reading its own signal, each loop about ten times slower than the
# one inside it.
#   current: PI on i -> v, zero on the electrical pole R/L = 1250 rad/s, so the loop is
#            Kp/(L s): crossover Kp/L = 6250 rad/s;
#   speed:   PI on w -> the current loop's set-point, zero on the mechanical pole b/J =
#            286 rad/s, so the loop is k Kp/(J s): crossover 600 rad/s;
#   position: P on theta -> the speed loop's set-point, crossover Kp = 30 rad/s.
# The position is read by the encoder through the scenario's sensor (its noise), the
# current by a shunt of its own (its own noise); the speed is read exactly. A
# load torque of 2 mN m (0.04 A of motor current) comes on at 0.25 s: the speed loop's
# integral takes it out, so the position returns to 1 rad.
name: dc_motor_cascade
description: DC motor position drive, current (20 kHz) in speed (2 kHz) in position (200 Hz)
duration: 0.4            # s: 13 time constants of the position loop (1/30 s)
log_period: 1.0e-4       # s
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
    tau_load: rotor.tau_load      # load torque [N m]
  output: rotor.theta             # position [rad], read by the encoder
  initial_state: {motor.i: 0.0, rotor.theta: 0.0, rotor.w: 0.0}

# Outer loops first: each controller's reference is the set-point or the held output of a
# controller above it; the last one drives the plant input `command`.
controllers:
  - name: position
    type: pid
    period: 5.0e-3       # s, 200 Hz
    Kp: 30.0             # (rad/s)/rad
    discretize: tustin   # reads rotor.theta through the sensor (plant.output)
  - name: speed
    type: pid
    period: 5.0e-4       # s, 2 kHz
    reference: position  # the position loop's output [rad/s]
    feedback: rotor.w    # read exactly
    Kp: 4.2e-3           # A/(rad/s): J * 600 rad/s / k
    Ki: 1.2              # A/rad: Kp * b/J
    discretize: tustin
  - name: current
    type: pid
    period: 5.0e-5       # s, 20 kHz
    reference: speed     # the speed loop's output [A]
    feedback: shunt      # motor.i through the current sensor below
    command: v
    Kp: 50.0             # V/A: L * 6250 rad/s
    Ki: 62500.0          # V/(A s): Kp * R/L
    discretize: tustin

# The current loop's sensor, with draws of its own.
sensors:
  shunt: {output: motor.i, noise: {std: 2.0e-3, seed: 3}}   # A

setpoint: {type: step, value: 1.0}   # rad

disturbances:
  inputs:
    tau_load: {type: step, value: 2.0e-3, time: 0.25}   # N m
  sensor_noise: {std: 1.0e-4, seed: 7}                   # rad, one draw per position tick

# Without `loop`, a spec is on the position loop: the scenario's output against the
# set-point. With `loop: NAME`, on that controller's loop: its reference (the held output
# of the loop outside it) against its feedback, its own held output as u.
specs:
  - {metric: overshoot_pct, max: 5.0}
  - {metric: settling_time_2, to: 0.25, max: 0.2}                # s, before the load
  - {metric: disturbance_peak, after: 0.25, max: 0.05}           # rad, the load's dip
  - {metric: time_in_band, band: 0.01, from: 0.25, max: 0.32}    # s: back within 0.01 rad
  - {metric: max_abs_u, loop: speed, max: 0.2}                   # A: the current demanded
  - {metric: disturbance_peak, after: 0.25, loop: speed, max: 8.0}   # rad/s: speed error under the load
  - {metric: iae, loop: current, max: 5.0e-4}                    # A s: the current's tracking error
  # Each loop's gain, broken at its command with the loops inside it closed (cosim analyze).
  - {metric: phase_margin_min, loop: position, min: 60.0}        # deg
  - {metric: phase_margin_min, loop: speed, min: 60.0}           # deg
  - {metric: phase_margin_min, loop: current, min: 60.0}         # deg
