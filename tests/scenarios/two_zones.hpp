// The two coupled thermal zones of scenarios/generic/two_zone_temperature.yaml (and of the
// scenarios and tests built on them), written out for the tests' own recursions, the check
// of their rest and of lifted poles against such a recursion's monodromy.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <complex>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "cosim/analysis/operating_point.hpp"
#include "cosim/lti/polynomial.hpp"

namespace cosim::test {

// A = [[-0.15, 0.05], [0.025, -0.075]] 1/s, B = diag(0.1, 0.05) K/kJ: T' = A T + B q.
inline Eigen::Matrix2d zones_A() {
  return (Eigen::Matrix2d() << -0.15, 0.05, 0.025, -0.075).finished();
}
inline Eigen::Matrix2d zones_B() { return (Eigen::Matrix2d() << 0.1, 0.0, 0.0, 0.05).finished(); }

// The zones over h [s] under held heat flows: expm of [[A, B], [0, 0]] h.
struct ZoneStep {
  Eigen::Matrix2d Ad, Bd;
};
inline ZoneStep zones_over(double h) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.topLeftCorner<2, 2>() = zones_A();
  M.topRightCorner<2, 2>() = zones_B();
  const Eigen::Matrix4d E = (M * h).exp();
  return {E.topLeftCorner<2, 2>(), E.topRightCorner<2, 2>()};
}

// The operating point's rest, both zones' temperatures and heat flows, against x and q [K,
// kW] to 1e-12.
inline void check_rest(const OperatingPoint& op, const Eigen::Vector2d& x,
                       const Eigen::Vector2d& q) {
  REQUIRE(op.state.has_value());
  CHECK((*op.state)(0) == Approx(x(0)).epsilon(1e-12));
  CHECK((*op.state)(1) == Approx(x(1)).epsilon(1e-12));
  REQUIRE(op.inputs.size() == 2);
  CHECK(op.inputs[0].value == Approx(q(0)).epsilon(1e-12));
  CHECK(op.inputs[1].value == Approx(q(1)).epsilon(1e-12));
}

// Each lifted pole is an eigenvalue of the recursion's monodromy, to 1e-9, and they are as
// many: the poles at 0 of no dynamics on either side (a PI's difference form has a state
// more than its realization; a reading overwritten before it is read; a hold overwritten
// within the period) aside.
inline void check_poles_of_monodromy(const Roots& lifted, const Eigen::MatrixXd& monodromy) {
  std::vector<std::complex<double>> dynamic, lifted_dynamic;
  for (const std::complex<double>& z : Eigen::VectorXcd(monodromy.eigenvalues())) {
    if (std::abs(z) > 1e-9) dynamic.push_back(z);
  }
  for (const std::complex<double>& z : lifted) {
    if (std::abs(z) > 1e-9) lifted_dynamic.push_back(z);
  }
  REQUIRE(lifted_dynamic.size() == dynamic.size());
  for (const std::complex<double>& z : lifted_dynamic) {
    const auto nearest = std::min_element(dynamic.begin(), dynamic.end(), [&](auto a, auto b) {
      return std::abs(a - z) < std::abs(b - z);
    });
    INFO("lifted pole " << z);
    CHECK(std::abs(*nearest - z) < 1e-9);
  }
}

}  // namespace cosim::test
