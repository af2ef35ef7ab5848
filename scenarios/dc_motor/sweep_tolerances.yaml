# Seed case 3's digital speed loop (digital_tustin.yaml: C(s) by Tustin) over the spread
# of real motors: R, L and k each uniform within +-10 % of the seed's values, the load's
# inertia J anywhere from 3.0e-7 to 4.5e-7 kg m^2 (the seed's 3.5e-7 inside), at two
# sample periods. `cosim sweep` runs 2 periods x 10 draws = 20 runs (the same 10 motors at
# each period) and reports the pass rate of the specs with its 95 % interval, the worst
# run of each spec and the key each metric is most sensitive to (docs/sweeps.md).
name: dc_motor_sweep_tolerances
description: DC motor speed loop, Tustin controller, motor constants +-10 % and the load inertia drawn
duration: 0.05           # s
log_period: 1.0e-5       # s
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
  output: rotor.w                 # speed [rad/s]
  initial_state: {motor.i: 0.0, rotor.theta: 0.0, rotor.w: 0.0}

controller:
  type: continuous
  period: 2.0e-5         # s: the grid below sets it
  num: [1.363, 545.2, 1417520.0]   # 1.363 (s^2 + 400 s + 1.04e6)
  den: [1.0, 2700.0, 0.0]          # s (s + 2700)
  discretize: tustin

setpoint: {type: step, value: 10.0}   # rad/s

specs:
  - {metric: time_in_band, band: 0.5, max: 0.01}   # inside 10 +- 0.5 rad/s within 10 ms
  - {metric: peak, max: 12.0}                      # rad/s
  - {metric: steady_state_error, max: 1.0e-3}      # rad/s
  - {metric: steady_state_error, min: -1.0e-3}
  - {metric: phase_margin_min, min: 40.0}          # deg: at 2e-5 s the hold leaves ~43 of the seed's 46 deg

sweep:
  seed: 2026
  samples: 10
  grid:
    controller.period: [5.0e-5, 2.0e-5]            # s
  draws:
    plant.components.motor.R: {distribution: uniform, min: 9.0, max: 11.0}         # ohm
    plant.components.motor.L: {distribution: uniform, min: 7.2e-3, max: 8.8e-3}    # H
    plant.components.motor.k: {distribution: uniform, min: 0.045, max: 0.055}      # N m/A
    plant.components.rotor.J: {distribution: uniform, min: 3.0e-7, max: 4.5e-7}     # kg m^2
  keep_traces: worst     # each spec's worst run's trace.csv and summary.json under traces/
