#include "cosim/lti/minimal_realization.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <limits>

namespace cosim {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

StateSpace dual(const StateSpace& ss) {
  return {ss.A.transpose(), ss.C.transpose(), ss.B.transpose(), ss.D.transpose(), ss.period_s};
}

// The controllable part by the staircase: rotate the states not yet reached so that what
// drives them (B, then the coupling from the block found last) enters through the first
// rank-many of them only; stop when that coupling has rank 0. What is left is driven by
// nothing but itself (its coupling from the reached states is below the tolerance).
StateSpace controllable_part(const StateSpace& ss) {
  const Index n = ss.states();
  const auto n2 = static_cast<double>(n * n);
  const double tol =
      10.0 * n2 * std::numeric_limits<double>::epsilon() * std::max(ss.A.norm(), ss.B.norm());
  MatrixXd A = ss.A, B = ss.B, C = ss.C;
  Index reached = 0;
  MatrixXd drive = B;  // (n - reached) x k: what drives the states not yet reached
  while (reached < n && drive.cols() > 0) {
    const Eigen::JacobiSVD<MatrixXd> svd(drive, Eigen::ComputeFullU);
    const Index rank = (svd.singularValues().array() > tol).count();
    if (rank == 0) break;
    const Index rest = n - reached;
    const MatrixXd U = svd.matrixU();
    A.bottomRows(rest) = U.transpose() * A.bottomRows(rest);
    A.rightCols(rest) = A.rightCols(rest) * U;
    B.bottomRows(rest) = U.transpose() * B.bottomRows(rest);
    C.rightCols(rest) = C.rightCols(rest) * U;
    drive = A.block(reached + rank, reached, rest - rank, rank);
    reached += rank;
  }
  // Nothing to leave out: the model as given, not its rotation (which would turn an exact
  // integrator's zero eigenvalue into rounding noise).
  if (reached == n) return ss;
  return {A.topLeftCorner(reached, reached), B.topRows(reached), C.leftCols(reached), ss.D,
          ss.period_s};
}

}  // namespace

StateSpace minimal_realization(const StateSpace& ss) {
  validate(ss);
  // Observable part of the controllable part: the controllable part of the dual, dualized.
  return dual(controllable_part(dual(controllable_part(ss))));
}

TransferFunction minimal_transfer_function(const StateSpace& siso) {
  return to_transfer_function(minimal_realization(siso));
}

}  // namespace cosim
