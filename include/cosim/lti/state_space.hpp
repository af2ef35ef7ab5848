// Linear state-space models x' = A x + B u, y = C x + D u (continuous, period_s == 0) or
// x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k] (discrete, period_s > 0), and their
// structural properties. Promises: conversions to and from SISO transfer functions,
// controllability/observability by numerical rank (SVD, MATLAB's default tolerance).
#pragma once

#include <Eigen/Dense>

#include "cosim/lti/transfer_function.hpp"

namespace cosim {

struct StateSpace {
  Eigen::MatrixXd A;      // n x n
  Eigen::MatrixXd B;      // n x m
  Eigen::MatrixXd C;      // p x n
  Eigen::MatrixXd D;      // p x m
  double period_s = 0.0;  // 0: continuous; > 0: discrete

  bool is_discrete() const { return period_s > 0.0; }
  Eigen::Index states() const { return A.rows(); }
  Eigen::Index inputs() const { return B.cols(); }
  Eigen::Index outputs() const { return C.rows(); }
};

// Throws InputError unless the dimensions agree, entries are finite and period_s >= 0.
void validate(const StateSpace& ss);

// The transfer function from input `input` to output `output` (0-based):
// C (xI - A)^-1 B + D, as [det(xI - A + B C) - det(xI - A)] / det(xI - A) + D.
// Leading numerator coefficients that are rounding noise of that difference are trimmed.
TransferFunction to_transfer_function(const StateSpace& ss, Eigen::Index input = 0,
                                      Eigen::Index output = 0);

// Controllable canonical form (scipy's tf2ss): A has -den[1..n] in its first row and ones on
// the subdiagonal, B = e1, C = num[1..n] - num[0] den[1..n], D = num[0] (num padded to den's
// length). Throws InputError for an improper transfer function (deg num > deg den).
StateSpace to_state_space(const TransferFunction& tf);

Roots poles(const StateSpace& ss);

// [B, A B, ..., A^(n-1) B] and its transpose-dual [C; C A; ...; C A^(n-1)].
Eigen::MatrixXd controllability_matrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
Eigen::MatrixXd observability_matrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);

// Numerical rank: singular values above max(rows, cols) * eps * largest singular value.
Eigen::Index numerical_rank(const Eigen::MatrixXd& M);

bool is_controllable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
bool is_observable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);

// Steady-state gain matrix (outputs x inputs): D - C A^-1 B (continuous) or
// D + C (I - A)^-1 B (discrete). Throws InputError when A has an eigenvalue at s = 0 / z = 1
// (the matrix to invert is singular): use dc_gain of a transfer function for the +-infinity
// of an integrating channel.
Eigen::MatrixXd dc_gain(const StateSpace& ss);

}  // namespace cosim
