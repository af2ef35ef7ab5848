#include "cosim/lti/pole_placement.hpp"

#include <string>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim {
namespace {

using Eigen::MatrixXd;
using Eigen::RowVectorXd;

// The checks both methods need; returns the conjugate pairing of the poles.
RootPairing check_placement_request(const MatrixXd& A, const MatrixXd& B, const Roots& poles) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || B.rows() != n) {
    throw InputError("pole placement: A is " + std::to_string(A.rows()) + "x" +
                     std::to_string(A.cols()) + " and B is " + std::to_string(B.rows()) + "x" +
                     std::to_string(B.cols()) + " (need A n x n, B n x 1)");
  }
  if (B.cols() != 1) {
    throw InputError("pole placement: only single-input systems are supported (B has " +
                     std::to_string(B.cols()) + " columns)");
  }
  if (static_cast<Eigen::Index>(poles.size()) != n) {
    throw InputError("pole placement: " + std::to_string(poles.size()) +
                     " poles requested for a system with " + std::to_string(n) +
                     " states (need exactly one per state)");
  }
  RootPairing pairing = pair_conjugates(poles);
  if (pairing.unpaired) {
    throw InputError("pole placement: the pole " + number_text(*pairing.unpaired) +
                     " has no complex-conjugate partner; a real gain K can only place "
                     "conjugate-closed sets");
  }
  const Eigen::Index rank = numerical_rank(controllability_matrix(A, B));
  if (rank < n) {
    throw InputError("pole placement: (A, B) is not controllable (controllability matrix rank " +
                     std::to_string(rank) + " < " + std::to_string(n) +
                     "), so some eigenvalues cannot be moved");
  }
  return pairing;
}

}  // namespace

RowVectorXd place_ackermann(const MatrixXd& A, const MatrixXd& B, const Roots& poles) {
  check_placement_request(A, B, poles);
  const Eigen::Index n = A.rows();
  const Eigen::VectorXd phi = poly_from_roots(poles);
  // phi(A) by Horner's rule.
  MatrixXd phi_A = MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < phi.size(); ++i) {
    phi_A = phi_A * A + phi[i] * MatrixXd::Identity(n, n);
  }
  // e_n' Ctrb^-1 = the row x with x Ctrb = e_n', i.e. Ctrb' x' = e_n.
  const Eigen::VectorXd last_row =
      controllability_matrix(A, B).transpose().fullPivLu().solve(Eigen::VectorXd::Unit(n, n - 1));
  return last_row.transpose() * phi_A;
}

RowVectorXd place(const MatrixXd& A, const MatrixXd& B, const Roots& poles) {
  const RootPairing pairing = check_placement_request(A, B, poles);
  const Eigen::Index n = A.rows();
  if (n == 0) return RowVectorXd(0);

  // Q' b = beta e1 by one Householder reflection (QR of the column b).
  const Eigen::HouseholderQR<MatrixXd> qr(B);
  const MatrixXd Q = qr.householderQ();
  const double beta = qr.matrixQR()(0, 0);
  // Hessenberg reduction of Q' A Q; its reflectors act on rows/columns 2..n, so e1 is kept.
  const Eigen::HessenbergDecomposition<MatrixXd> hessenberg(Q.transpose() * A * Q);
  const MatrixXd H = hessenberg.matrixH();
  const MatrixXd T = Q * MatrixXd(hessenberg.matrixQ());

  // Divisors of K_H = e_n' phi(H) / (beta prod h(i+1,i)), used one per pole factor.
  std::vector<double> divisors{beta};
  for (Eigen::Index i = 0; i + 1 < n; ++i) divisors.push_back(H(i + 1, i));
  std::size_t next_divisor = 0;
  const MatrixXd I = MatrixXd::Identity(n, n);
  RowVectorXd row = RowVectorXd::Unit(n, n - 1);
  for (const double p : pairing.real_roots) {
    row = row * (H - p * I) / divisors[next_divisor++];
  }
  for (const std::complex<double> p : pairing.upper_pair_members) {
    const RowVectorXd rH = row * H;
    row = (rH * H - 2.0 * p.real() * rH + std::norm(p) * row) /
          (divisors[next_divisor] * divisors[next_divisor + 1]);
    next_divisor += 2;
  }
  return row * T.transpose();
}

double reference_gain(const StateSpace& plant, const RowVectorXd& K) {
  validate(plant);
  if (plant.inputs() != 1 || plant.outputs() != 1) {
    throw InputError("reference gain: needs a single-input single-output plant (this one has " +
                     std::to_string(plant.inputs()) + " inputs, " +
                     std::to_string(plant.outputs()) + " outputs)");
  }
  if (K.size() != plant.states()) {
    throw InputError("reference gain: K has " + std::to_string(K.size()) +
                     " entries for a plant with " + std::to_string(plant.states()) + " states");
  }
  const Eigen::Index n = plant.states();
  const MatrixXd closed = plant.A - plant.B * K;
  const MatrixXd steady =
      plant.is_discrete() ? MatrixXd(MatrixXd::Identity(n, n) - closed) : MatrixXd(-closed);
  const Eigen::FullPivLU<MatrixXd> lu(steady);
  if (!lu.isInvertible()) {
    throw InputError(std::string("reference gain: the closed loop A - B K has a pole at ") +
                     (plant.is_discrete() ? "z = 1" : "s = 0") +
                     ", so its DC gain is not finite and no kr gives unit gain");
  }
  const MatrixXd output = plant.C - plant.D * K;
  const Eigen::VectorXd x_per_r = lu.solve(plant.B);
  const double dc = (output * x_per_r)(0) + plant.D(0, 0);
  const double scale = output.norm() * x_per_r.norm() + std::abs(plant.D(0, 0));
  // Zero to roundoff, or so near zero that kr = 1 / dc would be a billion times the size the
  // gain's terms have: kr would amplify roundoff, or a zero at DC the model nearly has, into
  // an output of absurd size (a speed output under a loop that holds an angle).
  constexpr double kZeroGainRelative = 1e-9;
  if (std::abs(dc) <= kZeroGainRelative * scale) {
    throw InputError("reference gain: the closed loop's DC gain from r to y is " + number_text(dc) +
                     ", zero to within 1e-9 of its terms' size " + number_text(scale) +
                     " (a zero at " + std::string(plant.is_discrete() ? "z = 1" : "s = 0") +
                     "), so no kr gives unit gain");
  }
  return 1.0 / dc;
}

}  // namespace cosim
