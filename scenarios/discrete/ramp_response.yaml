# Seed case 2, first exercise: the difference equation 4 y(k+2) - 3 y(k) = u(k) (the seed's
# statement prints "- y(k)"; its solution and poles +-sqrt(3)/2 use -3), W(z) = 1/(4 z^2 - 3),
# driven from rest (y(0) = y(1) = 0) by the ramp u(k) = k. Exactly, with a = sqrt(3)/2:
#   y(k) = 8.04145 a^k - 0.04145 (-a)^k - 8 + k,   y = 0, 0, 0, 0.25, 0.5, 0.9375, ...
# Open loop: the set-point is the plant's input. `cosim analyze` prints the residues of
# Y(z)/z, this closed form and its transient (+-a modes) / steady-state (-8 + k) split.
name: discrete_ramp_response
description: 4 y(k+2) - 3 y(k) = u(k) from rest, u(k) = k
duration: 20             # samples (no period: time is counted in samples), k = 0..20

plant:
  discrete:
    difference_equation:
      form: forward      # a_n y(k+n) + ... + a_0 y(k) = b_m u(k+m) + ... + b_0 u(k)
      y: [4, 0, -3]      # 4 y(k+2) + 0 y(k+1) - 3 y(k)
      u: [1]             # = u(k)
      initial_y: [0, 0]  # y(0), y(1)

setpoint: {type: ramp, slope: 1}   # u(k) = k
