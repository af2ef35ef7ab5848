#include "cosim/lti/delayed_zoh.hpp"

#include <cmath>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/discretize.hpp"

namespace cosim {

StateSpace delayed_zoh(const StateSpace& plant, double period_s, double delay_s) {
  // c2d checks the plant and the period.
  const StateSpace plain = c2d(plant, period_s, DiscretizationMethod::zoh);
  if (!(delay_s >= 0.0 && delay_s < period_s)) {
    throw InputError("sampled model with a computation delay: the delay " + number_text(delay_s) +
                     " s must be at least 0 and below the period " + number_text(period_s) + " s");
  }
  if (delay_s == 0.0 && plant.D.isZero(0.0)) return plain;

  const Eigen::Index n = plant.states();
  const Eigen::Index m = plant.inputs();
  const Eigen::Index p = plant.outputs();
  // The new command acts over the last T - tau of the period; the old one over the first
  // tau, and its effect then moves on freely for T - tau. B1 is formed as a product, not as
  // Bd - B0, which would lose its relative precision when tau is small.
  const StateSpace after = c2d(plant, period_s - delay_s, DiscretizationMethod::zoh);
  Eigen::MatrixXd B1 = Eigen::MatrixXd::Zero(n, m);
  if (delay_s > 0.0) B1 = after.A * c2d(plant, delay_s, DiscretizationMethod::zoh).B;

  StateSpace d{Eigen::MatrixXd::Zero(n + m, n + m), Eigen::MatrixXd::Zero(n + m, m),
               Eigen::MatrixXd::Zero(p, n + m), Eigen::MatrixXd::Zero(p, m), period_s};
  d.A.topLeftCorner(n, n) = plain.A;
  d.A.topRightCorner(n, m) = B1;
  d.B.topRows(n) = after.B;
  d.B.bottomRows(m).setIdentity();
  d.C.leftCols(n) = plant.C;
  d.C.rightCols(m) = plant.D;
  return d;
}

}  // namespace cosim
