#include "cosim/lti/minimal_realization.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <utility>

namespace cosim {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

StateSpace dual(const StateSpace& ss) {
  return {ss.A.transpose(), ss.C.transpose(), ss.B.transpose(), ss.D.transpose(), ss.period_s};
}

// A model split by the staircase: the part kept, and the state matrix of the part left out
// (0 x 0 when nothing is), in the rotated coordinates, whose eigenvalues are the modes left out.
struct Split {
  StateSpace kept;
  MatrixXd left_out;
};

// The controllable part by the staircase: rotate the states not yet reached so that what
// drives them (B, then the coupling from the block found last) enters through the first
// rank-many of them only; stop when that coupling has rank 0. What is left is driven by
// nothing but itself (its coupling from the reached states is below the tolerance).
Split controllable_part(const StateSpace& ss) {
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
  if (reached == n) return {ss, MatrixXd(0, 0)};
  return {{A.topLeftCorner(reached, reached), B.topRows(reached), C.leftCols(reached), ss.D,
           ss.period_s},
          A.bottomRightCorner(n - reached, n - reached)};
}

// The minimal realization and the state matrices of the two parts it leaves out.
struct Reduction {
  StateSpace minimal;
  MatrixXd uncontrollable, unobservable;
};

Reduction reduce(const StateSpace& ss) {
  validate(ss);
  // Observable part of the controllable part: the controllable part of the dual, dualized.
  const Split controllable = controllable_part(ss);
  const Split observable = controllable_part(dual(controllable.kept));
  return {dual(observable.kept), controllable.left_out, observable.left_out.transpose()};
}

Roots eigenvalues(const MatrixXd& A) {
  if (A.size() == 0) return {};
  const Eigen::VectorXcd eig = A.eigenvalues();
  return Roots(eig.data(), eig.data() + eig.size());
}

}  // namespace

StateSpace minimal_realization(const StateSpace& ss) { return reduce(ss).minimal; }

MinimalSplit minimal_split(const StateSpace& ss) {
  Reduction r = reduce(ss);
  MinimalSplit split{std::move(r.minimal), eigenvalues(r.uncontrollable), {}};
  const Roots unseen = eigenvalues(r.unobservable);
  split.hidden.insert(split.hidden.end(), unseen.begin(), unseen.end());
  // The left-out blocks carry the staircase's rounding: a rotor angle's exact 0 comes out
  // near 0. A mode grows when it is off the stability boundary by more than sqrt(eps) of
  // the model's scale, which no rounding reaches and no model means less than.
  const double margin =
      std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, ss.A.norm());
  for (const std::complex<double>& m : split.hidden) {
    const bool grows = ss.is_discrete() ? std::abs(m) > 1.0 + margin : m.real() > margin;
    if (grows) split.growing.push_back(m);
  }
  return split;
}

TransferFunction minimal_transfer_function(const StateSpace& siso) {
  return to_transfer_function(minimal_realization(siso));
}

}  // namespace cosim
