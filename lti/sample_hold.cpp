#include "cosim/lti/sample_hold.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include "cosim/core/error.hpp"

namespace cosim {

std::string_view hold_name(HoldKind kind) {
  switch (kind) {
    case HoldKind::zero_order:
      return "zoh";
    case HoldKind::first_order:
      return "foh";
    case HoldKind::triangle:
      return "triangle";
  }
  return "zoh";
}

StateSpace sampled_through_hold(const StateSpace& plant, double period_s, HoldKind kind) {
  if (plant.is_discrete()) throw InputError("sampled model through a hold: the plant is discrete");
  if (!(period_s > 0.0)) throw InputError("sampled model through a hold: the period must be > 0");
  if (kind == HoldKind::zero_order) {
    throw InputError("sampled model through a hold: the zero-order hold's is delayed_zoh");
  }
  if (kind == HoldKind::first_order && !plant.D.isZero(0.0)) {
    throw InputError(
        "sampled model through a first-order hold: the plant has feedthrough D, so y(k) reads "
        "the hold's extrapolation 2 c(k-1) - c(k-2), which this model does not keep");
  }
  const Eigen::Index n = plant.states();
  const Eigen::Index m = plant.inputs();
  const Eigen::Index p = plant.outputs();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 2 * m, n + 2 * m);
  M.topLeftCorner(n, n) = plant.A * period_s;
  M.block(0, n, n, m) = plant.B * period_s;
  M.block(n, n + m, m, m).setIdentity();
  const Eigen::MatrixXd E = M.exp();
  const Eigen::MatrixXd G2 = E.block(0, n, n, m);
  const Eigen::MatrixXd G3 = E.block(0, n + m, n, m);

  StateSpace d{Eigen::MatrixXd::Zero(n + m, n + m), Eigen::MatrixXd::Zero(n + m, m),
               Eigen::MatrixXd::Zero(p, n + m), Eigen::MatrixXd::Zero(p, m), period_s};
  d.A.topLeftCorner(n, n) = E.topLeftCorner(n, n);
  const bool triangle = kind == HoldKind::triangle;
  d.A.topRightCorner(n, m) = triangle ? Eigen::MatrixXd(G2 - G3) : Eigen::MatrixXd(-G3);
  d.B.topRows(n) = triangle ? G3 : Eigen::MatrixXd(G2 + G3);
  d.B.bottomRows(m).setIdentity();
  d.C.leftCols(n) = plant.C;
  d.C.rightCols(m) = plant.D;
  return d;
}

}  // namespace cosim
