# Seed case 3's digital speed loop (Tustin at T = 1e-4 s, as digital_tustin.yaml) over the
# spread of real drives: R, L, k and the load's inertia J each uniform within +-10 % of the
# seed's values, and a Gaussian tachometer noise (std 0.05 rad/s) with its own seed in every
# run. `cosim sweep` runs the 200 draws and reports the pass rate of the specs e1-e3 with its
# 95 % interval, the worst run of each and which parameter drives the failures (the rank
# correlations in sweep.json, docs/sweeps.md). At T = 1e-4 s the hold's lag leaves about
# 33 deg of the analog loop's 46 deg phase margin (digital_tustin.yaml), so e1 and the
# peak fail in every run, the worst where k is small; e2 and e3 hold in every run.
name: dc_motor_monte_carlo
description: DC motor speed loop, Tustin at 1e-4 s, R, L, k, J +-10 % and 200 noise seeds
duration: 0.05           # s: the step settles in about 10 ms
log_period: 1.0e-4       # s: the ticks (the loop gain's specs do not read the trace)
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
  output: rotor.w                 # speed [rad/s], measured by the tachometer
  initial_state: {motor.i: 0.0, rotor.theta: 0.0, rotor.w: 0.0}

controller:
  type: continuous
  period: 1.0e-4         # s
  num: [1.363, 545.2, 1417520.0]   # 1.363 (s^2 + 400 s + 1.04e6)
  den: [1.0, 2700.0, 0.0]          # s (s + 2700)
  discretize: tustin

setpoint: {type: step, value: 10.0}   # rad/s

disturbances:
  sensor_noise: {std: 0.05, seed: 1}   # rad/s, one draw per tick; the sweep draws the seed

specs:
  # The seed's e1-e3, on the loop gain L = C(z) P_zoh(z) of each drawn motor:
  - {metric: phase_margin_min, min: 45.0}                               # e1: deg
  - {metric: loop_gain_min, below_rad_s: 6.283185307179586, min: 30.0}  # e2: dB below 2 pi rad/s
  - {metric: loop_gain_max, above_rad_s: 2.0e4, max: -20.0}             # e3: dB above 2e4 rad/s
  - {metric: peak, max: 12.0}                                           # rad/s, on the trace

sweep:
  seed: 2026
  samples: 200
  noise_seed: per_run
  draws:
    plant.components.motor.R: {distribution: uniform, min: 9.0, max: 11.0}         # ohm
    plant.components.motor.L: {distribution: uniform, min: 7.2e-3, max: 8.8e-3}    # H
    plant.components.motor.k: {distribution: uniform, min: 0.045, max: 0.055}      # N m/A
    plant.components.rotor.J: {distribution: uniform, min: 3.15e-7, max: 3.85e-7}   # kg m^2
