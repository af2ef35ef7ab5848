// Difference equations of SISO discrete systems, in the two forms textbooks use, and their
// discrete transfer functions:
//  - forward form  a_n y(k+n) + ... + a_0 y(k) = b_m u(k+m) + ... + b_0 u(k), stored in
//    DESCENDING order [a_n, ..., a_0], [b_m, ..., b_0]: exactly the coefficients of the
//    denominator and numerator of G(z) in z;
//  - delay form    a_0 y(k) + a_1 y(k-1) + ... + a_n y(k-n) = b_0 u(k) + ... + b_m u(k-m),
//    stored in order of increasing delay [a_0, ..., a_n], [b_0, ..., b_m]: the coefficients
//    of G in z^-1.
// Promises: conversions validate (InputError for empty coefficient lists, a zero leading
// y coefficient, a non-causal forward form m > n, an improper or continuous transfer
// function) and return normalized forms (a monic y coefficient: a_n = 1 / a_0 = 1; no
// absent trailing delay terms).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "cosim/lti/transfer_function.hpp"

namespace cosim {

struct ForwardDifferenceEquation {
  Eigen::VectorXd y_coefficients;  // [a_n, ..., a_0]: a_n y(k+n) + ... + a_0 y(k)
  Eigen::VectorXd u_coefficients;  // [b_m, ..., b_0]: b_m u(k+m) + ... + b_0 u(k)
};

struct DelayDifferenceEquation {
  Eigen::VectorXd y_coefficients;  // [a_0, ..., a_n]: a_0 y(k) + a_1 y(k-1) + ...
  Eigen::VectorXd u_coefficients;  // [b_0, ..., b_m]: b_0 u(k) + b_1 u(k-1) + ...
};

// G(z) = (b_m z^m + ... + b_0) / (a_n z^n + ... + a_0). period_s > 0 (1: time in samples).
TransferFunction to_transfer_function(const ForwardDifferenceEquation& equation,
                                      double period_s = 1.0);
// G(z) = (b_0 + b_1 z^-1 + ...) / (a_0 + a_1 z^-1 + ...), multiplied through by z^max(n, m).
TransferFunction to_transfer_function(const DelayDifferenceEquation& equation,
                                      double period_s = 1.0);

// Both need a discrete, proper transfer function (deg num <= deg den).
ForwardDifferenceEquation to_forward_difference_equation(const TransferFunction& tf);
DelayDifferenceEquation to_delay_difference_equation(const TransferFunction& tf);

// y(0..N-1) for u(0..N-1) from rest (y and u zero before k = 0), by the recursion
// y(k) = (sum_i b_i u(k-i) - sum_{i>=1} a_i y(k-i)) / a_0: the definition of the equation,
// used to check closed forms.
std::vector<double> simulate_from_rest(const DelayDifferenceEquation& equation,
                                       const std::vector<double>& u);

}  // namespace cosim
