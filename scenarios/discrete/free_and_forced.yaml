# Seed case 2, second exercise: x(k+1) = A x(k) + B u(k), y(k) = C x(k) with
# A = diag(0.5, 2), B = [2, 1]', C = [1, 2], from x0 = [1, 2]' under u(k) = (-1)^k.
#   free:    y(k) = 0.5^k + 4 * 2^k
#   forced:  y(k) = -2 (-1)^k + (4/3) 0.5^k + (2/3) 2^k
#   G(z) = (4 z - 5) / (z^2 - 2.5 z + 1), i.e. y(k) - 2.5 y(k-1) + y(k-2) = 4 u(k-1) - 5 u(k-2)
# The run's trace is their sum; `cosim analyze` prints both closed forms and says why the
# forced response has no transient/steady-state split (the system pole 2 is unstable).
name: discrete_free_and_forced
description: diag(0.5, 2) state space from x0 = [1, 2] under (-1)^k
duration: 20             # samples, k = 0..20

plant:
  discrete:
    state_space:
      A: [[0.5, 0.0], [0.0, 2.0]]
      B: [2.0, 1.0]      # a column (one input)
      C: [1.0, 2.0]      # a row (one output)
      D: 0.0
      x0: [1.0, 2.0]

setpoint: {type: alternating}      # u(k) = (-1)^k, at the plant's period
