# Seed case 1, antenna elevation, design 2's lead controller C(s) = 2000 (s + 10)/(s + 80)
# by Tustin at T = 0.05 s, on a processor where the control computation takes from 5 to
# 70 ms (uniform), so that about a third of the jobs outlast the period (docs/timing.md
# "Execution time and overruns"). A job's command reaches the converter when the job
# ends; a job still computing at the next tick overruns it:
#   overrun: skip  - the ticks that come while it computes are dropped (the next job is
#                    the first tick after it ends);
#   overrun: delay - the next job starts when it ends, late, and catches up later.
# `cosim compare` runs both policies against computations that always fit (5 to 40 ms):
#   fitting (either policy): overshoot 9.0 %, the latency alone;
#   skip:  70 jobs of 101 ticks, 32 overran, overshoot 2.9 %;
#   delay: all 101 ticks' jobs, 50 overran, 49 started late, overshoot 17.3 %
# (one draw of the computation times each, seed 4: a sweep over the seed gives their
# spread). The loop analysis (the poles) sees the shortest computation, 5 ms, as the
# computation delay: the spread and the overruns show in the run only.
name: antenna_task_overrun
description: antenna elevation, lead controller at T = 0.05 s computing 5 to 70 ms, overruns skipped or delayed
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
  period: 0.05           # s
  zeros: [-10.0]         # rad/s
  poles: [-80.0]         # rad/s
  gain: 2000.0           # Kc
  discretize: tustin
  execution:             # each job's computation time [s], drawn per tick from its seed
    min: 0.005
    max: 0.07
    seed: 4
    overrun: skip        # skip or delay

setpoint: {type: step, value: 1.0}     # rad

specs:
  - {metric: overshoot_pct, max: 25.0}     # %
  - {metric: steady_state_error, max: 1.0e-3}

compare:
  controller.execution.overrun: [skip, delay]
  controller.execution.max: [0.04, 0.07]
