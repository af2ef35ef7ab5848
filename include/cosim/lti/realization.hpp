// Checks that a state-space model realizes a transfer function. to_state_space
// (lti/state_space.hpp) already gives the controllable canonical form; this is the proof
// that a realization, built by it or by hand, gives back H(z) = C (zI - A)^-1 B + D.
// Method: both sides are real rational functions of degree at most n_ss and n_tf, so their
// difference has a numerator of degree at most n_ss + n_tf; agreement at n_ss + n_tf + 1
// distinct points makes them equal. The points lie in the upper half plane on a circle
// of radius 1 + 2 max(|pole|) (clear of every pole), with the resolvent solved by LU.
#pragma once

#include <Eigen/Dense>

#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

// max over the points of |H_ss - H_tf|, divided by max |H_tf| (1 when H_tf vanishes there).
double realization_error(const StateSpace& ss, const TransferFunction& tf, Eigen::Index input = 0,
                         Eigen::Index output = 0);

// realization_error <= relative_tol; the default is far above the rounding of small models
// (1e-15) and far below any wrong coefficient.
bool realizes(const StateSpace& ss, const TransferFunction& tf, double relative_tol = 1e-9);

}  // namespace cosim
