// The check of a return difference (analysis/cascade_loop_gains.hpp) against a test's own
// L(z) = Y (zI - F)^-1 G + D: its least singular value sigma(w) of I + L(exp(j w T)), here
// 1 / ||(I + L)^-1||, from the largest eigenvalue of M^H M with M = (I + L)^-1, rather than
// the SVD the code takes (the least eigenvalue of (I + L)^H (I + L) would lose the digits
// that an integrator's large singular value squares away near z = 1).
#pragma once

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "cosim/analysis/cascade_loop_gains.hpp"

namespace cosim::test {

struct ReturnDifferenceModel {
  Eigen::MatrixXd F, G, Y;
  double period_s;
  Eigen::MatrixXd D = {};  // none: zero

  double least_singular_value(double w_rad_s) const {
    using Complex = std::complex<double>;
    const Complex z = std::polar(1.0, w_rad_s * period_s);
    const Eigen::MatrixXcd zI_F =
        z * Eigen::MatrixXcd::Identity(F.rows(), F.cols()) - F.cast<Complex>();
    Eigen::MatrixXcd I_L = Eigen::MatrixXcd::Identity(Y.rows(), G.cols()) +
                           Y.cast<Complex>() * zI_F.partialPivLu().solve(G.cast<Complex>());
    if (D.size() != 0) I_L += D.cast<Complex>();
    const Eigen::MatrixXcd M = I_L.inverse();
    const Eigen::VectorXd gram =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(M.adjoint() * M).eigenvalues();
    return 1.0 / std::sqrt(gram(gram.size() - 1));
  }
};

// d's least singular value is the model's at d's frequency, and a scan of 20000
// frequencies over (0, pi/T] finds none smaller (nor one smaller than it by 1e-6 relative).
inline void check_least_singular_value(const ReturnDifference& d, const ReturnDifferenceModel& m) {
  REQUIRE(d.refusal.empty());
  REQUIRE(d.least_singular_value);
  const double s = *d.least_singular_value;
  CHECK(d.period_s == m.period_s);
  CHECK(s == Approx(m.least_singular_value(d.at_rad_s)).epsilon(1e-12));
  const double nyquist = std::numbers::pi / m.period_s;
  double scanned = std::numeric_limits<double>::infinity();
  for (int i = 1; i <= 20000; ++i)
    scanned = std::min(scanned, m.least_singular_value(nyquist * i / 20000.0));
  CHECK(s <= scanned + 1e-12);
  CHECK(s == Approx(scanned).epsilon(1e-6));
}

}  // namespace cosim::test
