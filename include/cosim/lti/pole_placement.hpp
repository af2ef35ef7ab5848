// State-feedback design for single-input systems: the gain K of u = -K x that puts the
// eigenvalues of A - B K at the requested poles (s-plane or z-plane alike: this is matrix
// algebra), and the reference gain kr of u = -K x + kr r for unit DC gain from r to y.
// Promises: InputError when (A, B) is not controllable, when B has more than one column, or
// when the poles are not n values forming a conjugate-closed set (K must be real).
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "cosim/lti/state_space.hpp"

namespace cosim {

// Ackermann's formula K = e_n' Ctrb^-1 phi(A), phi the desired characteristic polynomial.
// The textbook method: exact in exact arithmetic, but Ctrb and phi(A) grow like ||A||^n,
// so it loses digits as n grows; kept as the reference for small systems.
Eigen::RowVectorXd place_ackermann(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                   const std::vector<std::complex<double>>& poles);

// The method to use. An orthogonal similarity T (Householder, then Eigen's Hessenberg
// reduction, which keeps e1 fixed) brings (A, b) to controller-Hessenberg form
// H = T' A T, T' b = beta e1. There Ctrb is upper triangular, so Ackermann reduces to
// K_H = e_n' phi(H) / (beta prod h(i+1, i)), evaluated in factored form, one (real or
// conjugate-pair) factor at a time, each followed by a division by one of the divisors so
// the intermediate row stays of moderate size; K = K_H T'. No inverse of an ill-conditioned
// Krylov matrix and no polynomial coefficients are formed; repeated poles are fine.
Eigen::RowVectorXd place(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const std::vector<std::complex<double>>& poles);

// kr = 1 / (DC gain of the loop u = -K x + kr r with kr = 1): the DC gain is
// (C - D K)(-(A - B K))^-1 B + D (continuous) or (C - D K)(I - (A - B K))^-1 B + D (discrete).
// Single input, single output. Throws InputError when the closed loop has a pole at s = 0 /
// z = 1 or its DC gain is zero (no kr can give unit gain): |dc| <= 1e-9 (||C - D K|| ||x_r|| +
// |D|), x_r the steady state per unit r, the size its terms have.
double reference_gain(const StateSpace& plant, const Eigen::RowVectorXd& K);

}  // namespace cosim
