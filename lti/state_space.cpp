#include "cosim/lti/state_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "cosim/core/error.hpp"

namespace cosim {
namespace {

// Leading numerator coefficients below this fraction of the coefficients they were computed
// from are cancellation noise (the exact value is 0); the noise itself is near 1e-16.
constexpr double kNumeratorNoise = 1e-10;

std::string shape(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

// Monic characteristic polynomial det(xI - M) from the eigenvalues of M.
Eigen::VectorXd characteristic_polynomial(const Eigen::MatrixXd& M) {
  if (M.rows() == 0) return Eigen::VectorXd::Ones(1);
  const Eigen::VectorXcd eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues();
  return poly_from_roots(Roots(eigenvalues.begin(), eigenvalues.end()));
}

}  // namespace

void validate(const StateSpace& ss) {
  const Eigen::Index n = ss.A.rows();
  const bool consistent = ss.A.cols() == n && ss.B.rows() == n && ss.C.cols() == n &&
                          ss.D.rows() == ss.C.rows() && ss.D.cols() == ss.B.cols();
  if (!consistent) {
    throw InputError("state space: inconsistent dimensions A " + shape(ss.A) + ", B " +
                     shape(ss.B) + ", C " + shape(ss.C) + ", D " + shape(ss.D) +
                     " (need A n x n, B n x m, C p x n, D p x m)");
  }
  if (!ss.A.allFinite() || !ss.B.allFinite() || !ss.C.allFinite() || !ss.D.allFinite()) {
    throw InputError("state space: matrices must have finite entries");
  }
  if (!(ss.period_s >= 0.0) || !std::isfinite(ss.period_s)) {
    throw InputError("state space: period must be 0 (continuous) or positive, got " +
                     std::to_string(ss.period_s) + " s");
  }
}

TransferFunction to_transfer_function(const StateSpace& ss, Eigen::Index input,
                                      Eigen::Index output) {
  validate(ss);
  if (input < 0 || input >= ss.inputs() || output < 0 || output >= ss.outputs()) {
    throw InputError("state space to transfer function: input " + std::to_string(input) +
                     " / output " + std::to_string(output) + " out of range (system has " +
                     std::to_string(ss.inputs()) + " inputs, " + std::to_string(ss.outputs()) +
                     " outputs)");
  }
  const Eigen::VectorXd den = characteristic_polynomial(ss.A);
  const Eigen::VectorXd closed =
      characteristic_polynomial(ss.A - ss.B.col(input) * ss.C.row(output));
  const double d = ss.D(output, input);
  const Eigen::VectorXd num = closed + (d - 1.0) * den;
  const Eigen::VectorXd scale = closed.cwiseAbs() + den.cwiseAbs();
  return make_transfer_function(poly_trim_relative(num, scale, kNumeratorNoise), den, ss.period_s);
}

StateSpace to_state_space(const TransferFunction& tf) {
  const TransferFunction h = make_transfer_function(tf.num, tf.den, tf.period_s);
  const Eigen::Index n = h.den.size() - 1;
  if (h.num.size() > h.den.size()) {
    throw InputError(
        "transfer function to state space: improper transfer function (numerator "
        "degree " +
        std::to_string(h.num.size() - 1) + " > denominator degree " + std::to_string(n) +
        ") has no state-space realization");
  }
  Eigen::VectorXd num = Eigen::VectorXd::Zero(n + 1);
  num.tail(h.num.size()) = h.num;
  StateSpace ss{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 1),
                Eigen::MatrixXd::Zero(1, n), Eigen::MatrixXd::Constant(1, 1, num[0]), h.period_s};
  if (n == 0) return ss;
  ss.A.row(0) = -h.den.tail(n).transpose();
  ss.A.diagonal(-1).setOnes();
  ss.B(0, 0) = 1.0;
  ss.C.row(0) = (num.tail(n) - num[0] * h.den.tail(n)).transpose();
  return ss;
}

Roots poles(const StateSpace& ss) {
  validate(ss);
  if (ss.states() == 0) return {};
  const Eigen::VectorXcd eigenvalues =
      Eigen::EigenSolver<Eigen::MatrixXd>(ss.A, false).eigenvalues();
  return Roots(eigenvalues.begin(), eigenvalues.end());
}

Eigen::MatrixXd controllability_matrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  if (A.cols() != n || B.rows() != n) {
    throw InputError("controllability matrix: A is " + shape(A) + " and B is " + shape(B) +
                     " (need A n x n, B n x m)");
  }
  Eigen::MatrixXd ctrb(n, n * m);
  Eigen::MatrixXd block = B;
  for (Eigen::Index k = 0; k < n; ++k) {
    ctrb.middleCols(k * m, m) = block;
    block = A * block;
  }
  return ctrb;
}

Eigen::MatrixXd observability_matrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  // The observability matrix of (A, C) is the transposed controllability matrix of (A', C').
  return controllability_matrix(A.transpose(), C.transpose()).transpose();
}

Eigen::Index numerical_rank(const Eigen::MatrixXd& M) {
  if (M.size() == 0) return 0;
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues();
  const double tol = static_cast<double>(std::max(M.rows(), M.cols())) *
                     std::numeric_limits<double>::epsilon() * sigma[0];
  return (sigma.array() > tol).count();
}

bool is_controllable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  return numerical_rank(controllability_matrix(A, B)) == A.rows();
}

bool is_observable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  return numerical_rank(observability_matrix(A, C)) == A.rows();
}

Eigen::MatrixXd dc_gain(const StateSpace& ss) {
  validate(ss);
  const Eigen::Index n = ss.states();
  // A pure gain (an input that reaches the output through no state, or not at all).
  if (n == 0) return ss.D;
  // Continuous: 0 = A x + B u gives x = -A^-1 B u. Discrete: x = A x + B u gives (I - A)^-1 B u.
  const Eigen::MatrixXd M =
      ss.is_discrete() ? Eigen::MatrixXd(Eigen::MatrixXd::Identity(n, n) - ss.A) : -ss.A;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
  if (!lu.isInvertible()) {
    throw InputError(std::string("dc_gain: the state matrix has an eigenvalue at ") +
                     (ss.is_discrete() ? "z = 1" : "s = 0") +
                     " (an integrator), so the steady-state gain is not finite");
  }
  return ss.D + ss.C * lu.solve(ss.B);
}

}  // namespace cosim
