# Seed case 3's speed loop (digital_tustin.yaml: the seed's C(s) by Tustin at T = 1e-4 s)
# on a motor whose rotor also has Coulomb friction, 0.5 mN m sliding and 0.7 mN m to
# break away (half and 0.7 of the viscous torque b w at 10 rad/s), tracking a 2 rad/s,
# 2 Hz sine through zero speed. Each time the set-point reverses, the rotor comes to rest
# and sticks until the integral of the controller has built up the motor torque past the
# static friction, then breaks away the other way: the flat spots of the speed around
# each zero crossing. Those switches (slipping forward, stuck, slipping backward) are
# events inside the plant that the integrator locates by root finding (docs/timing.md);
# the run reports their count. `cosim compare` runs it beside the same loop without
# Coulomb friction.
name: dc_motor_coulomb_friction
description: DC motor speed loop (Tustin at 1e-4 s) with Coulomb friction, 2 rad/s 2 Hz sine through zero speed
duration: 1.5            # s: three periods of the set-point
log_period: 1.0e-4       # s: a row per controller tick
solver:
  rtol: 1.0e-9
  atol: 1.0e-12

plant:
  components:
    motor: {type: dc_motor, R: 10.0, L: 8.0e-3, k: 0.05}   # ohm, H, N m/A
    rotor: {type: rotor, J: 3.5e-7, b: 1.0e-4, coulomb: 5.0e-4, static: 7.0e-4}   # kg m^2, N m s/rad, N m, N m
  connections:
    - motor.torque -> rotor.torque
    - rotor.w -> motor.w          # back-emf
  inputs:
    v: motor.v                    # armature voltage [V]
    tau_load: rotor.tau_load      # load torque [N m], none here
  output: rotor.w                 # speed [rad/s]

controller:
  type: continuous
  period: 1.0e-4         # s
  num: [1.363, 545.2, 1417520.0]   # 1.363 (s^2 + 400 s + 1.04e6)
  den: [1.0, 2700.0, 0.0]          # s (s + 2700)
  discretize: tustin

setpoint: {type: sine, amplitude: 2.0, frequency_hz: 2.0}   # rad/s

specs:
  # After the first period: the speed stays within 0.2 rad/s of the set-point, sticking
  # included (0.17 measured; 0.003 without Coulomb friction), and the drive needs no more
  # than 0.5 V (0.24 measured).
  - {metric: disturbance_peak, after: 0.5, max: 0.2}   # rad/s
  - {metric: max_abs_u, max: 0.5}                      # V

compare:
  plant.components.rotor.coulomb: [0.0, 5.0e-4]
