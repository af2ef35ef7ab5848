// The observer's error dynamics against an independent model: the antenna's exact ZOH
// model at T = 0.1 s computed here (Eigen's expm of [[A, B], [0, 0]] T, seed case 1's A, B
// in the seed's state order theta, w, u), the loop run by its own recursion
// x(k+1) = Ad x(k) + Bd u(k). The error e = x - x_hat must follow the powers of the form's
// error matrix, whose eigenvalues are the poles asked for (to 1e-9).
#include "cosim/controllers/observer_feedback.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <complex>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "cosim/core/error.hpp"

using namespace cosim;

namespace {

constexpr double kPeriod_s = 0.1;
const std::vector<std::string> kStateNames{"theta", "w", "u"};

// The antenna's Ad, Bd at T, y = theta.
StateSpace antenna_zoh() {
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.topLeftCorner<3, 3>() << 0.0, 1.0, 0.0, 0.0, -12.24, 0.2, 0.0, 0.0, -10.0;
  M.topRightCorner<3, 1>() << 0.0, 0.0, 10.0;
  const Eigen::Matrix4d E = (M * kPeriod_s).exp();
  Eigen::MatrixXd C(1, 3);
  C << 1.0, 0.0, 0.0;
  return {E.topLeftCorner<3, 3>(), E.topRightCorner<3, 1>(), C, Eigen::MatrixXd::Zero(1, 1),
          kPeriod_s};
}

// Sorted by real part, then imaginary part.
std::vector<std::complex<double>> sorted(std::vector<std::complex<double>> v) {
  std::sort(v.begin(), v.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return v;
}

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& M) {
  const Eigen::VectorXcd e = M.eigenvalues();
  return sorted(std::vector<std::complex<double>>(e.data(), e.data() + e.size()));
}

// The seed's pole-placement gains (poles 0.35, 0.45, 0.65) and kr = K1.
Eigen::RowVectorXd seed_K() {
  Eigen::RowVectorXd K(3);
  K << 171.6021, 15.1769, 0.1630;
  return K;
}

}  // namespace

TEST_CASE("the observer's error matrix has the poles asked for, in both forms", "[observer]") {
  const StateSpace zoh = antenna_zoh();
  const Roots real_poles{0.1, 0.2, 0.3};
  const Roots complex_poles{{0.2, 0.1}, {0.2, -0.1}, {0.3, 0.0}};
  for (const ObserverForm form : {ObserverForm::predictive, ObserverForm::current}) {
    for (const Roots& poles : {real_poles, complex_poles}) {
      const Eigen::VectorXd L = observer_gain(zoh, form, poles);
      // The error matrix formed here from the form's definition, not the library's.
      const Eigen::MatrixXd error = form == ObserverForm::predictive
                                        ? Eigen::MatrixXd(zoh.A - L * zoh.C)
                                        : Eigen::MatrixXd(zoh.A - L * zoh.C * zoh.A);
      const std::vector<std::complex<double>> got = eigenvalues(error);
      const std::vector<std::complex<double>> want = sorted(poles);
      REQUIRE(got.size() == 3);
      for (std::size_t i = 0; i < 3; ++i) CHECK(std::abs(got[i] - want[i]) < 1e-9);
    }
  }
}

TEST_CASE("the estimation error of a running loop follows the error matrix's powers",
          "[observer]") {
  const StateSpace zoh = antenna_zoh();
  const Roots poles{0.1, 0.2, 0.3};
  const Eigen::Vector3d x0(0.2, 0.0, 0.0);  // rad, rad/s, V: the observer starts at 0
  for (const ObserverForm form : {ObserverForm::predictive, ObserverForm::current}) {
    const Eigen::VectorXd L = observer_gain(zoh, form, poles);
    const Eigen::MatrixXd Phi = form == ObserverForm::predictive
                                    ? Eigen::MatrixXd(zoh.A - L * zoh.C)
                                    : Eigen::MatrixXd(zoh.A - L * zoh.C * zoh.A);
    ObserverFeedback controller(zoh, form, L, seed_K(), Eigen::VectorXd::Constant(1, 171.6021),
                                Eigen::Vector3d::Zero(), kStateNames);
    Eigen::VectorXd x = x0;
    Eigen::VectorXd e0;
    Eigen::MatrixXd Phi_k = Eigen::MatrixXd::Identity(3, 3);
    for (int k = 0; k < 30; ++k) {
      const double r = 1.0;  // rad
      // predictive: the estimate u(k) uses is the one made at k - 1;
      // current: the one made from y(k).
      const Eigen::VectorXd before = controller.estimate();
      const std::vector<double> y{(zoh.C * x)(0)};
      const double u = controller.update(r, y);
      const Eigen::VectorXd used =
          form == ObserverForm::predictive ? before : controller.estimate();
      const Eigen::VectorXd e = x - used;
      if (k == 0) e0 = e;
      CHECK((e - Phi_k * e0).norm() <= 1e-9 * e0.norm());
      // The command is the gains on the estimate the form uses.
      CHECK(u == Approx(-seed_K().dot(used) + 171.6021 * r).margin(1e-9));
      Phi_k = Phi * Phi_k;
      x = zoh.A * x + zoh.B * u;
    }
    // With the poles at most 0.3, 30 ticks leave 0.3^29 (~1e-15) of the first error.
    CHECK(Phi_k.norm() < 1e-12);
  }
}

TEST_CASE("an unobservable plant or a model with feedthrough is refused", "[observer]") {
  StateSpace zoh = antenna_zoh();
  // Measuring the converter's voltage u sees neither theta nor w (u does not depend on them).
  zoh.C << 0.0, 0.0, 1.0;
  CHECK_THROWS_WITH(observer_gain(zoh, ObserverForm::predictive, {0.1, 0.2, 0.3}),
                    Catch::Contains("not observable from the measured output"));
  StateSpace through = antenna_zoh();
  through.D(0, 0) = 0.5;
  CHECK_THROWS_WITH(
      ObserverFeedback(through, ObserverForm::current, Eigen::Vector3d::Zero(), seed_K(),
                       Eigen::VectorXd::Ones(1), Eigen::Vector3d::Zero(), kStateNames),
      Catch::Contains("feedthrough D"));
  // Two rows of K for a model of one input.
  CHECK_THROWS_WITH(ObserverFeedback(antenna_zoh(), ObserverForm::current, Eigen::Vector3d::Zero(),
                                     Eigen::MatrixXd::Zero(2, 3), Eigen::VectorXd::Ones(2),
                                     Eigen::Vector3d::Zero(), kStateNames),
                    Catch::Contains("one each per command"));
}

TEST_CASE("with two commands the estimation error still follows the error matrix's powers",
          "[observer]") {
  // The two thermal zones of scenarios/generic/two_zone_observer.yaml at T = 0.5 s, both
  // heaters as inputs, y = T1: Ad, Bd from expm of [[A, B], [0, 0]] T.
  constexpr double T = 0.5;
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.topLeftCorner<2, 2>() << -0.15, 0.05, 0.025, -0.075;
  M.topRightCorner<2, 2>() << 0.1, 0.0, 0.0, 0.05;
  const Eigen::Matrix4d E = (M * T).exp();
  const StateSpace zoh{E.topLeftCorner<2, 2>(), E.topRightCorner<2, 2>(),
                       Eigen::RowVector2d(1.0, 0.0), Eigen::RowVector2d::Zero(), T};
  const Eigen::Matrix2d K = (Eigen::Matrix2d() << 3.5, 0.5, 0.5, 8.5).finished();
  const Eigen::Vector2d kr(5.0, 10.0);
  const Roots poles{0.5, 0.6};
  for (const ObserverForm form : {ObserverForm::predictive, ObserverForm::current}) {
    const Eigen::VectorXd L = observer_gain(zoh, form, poles);
    const Eigen::MatrixXd Phi = form == ObserverForm::predictive
                                    ? Eigen::MatrixXd(zoh.A - L * zoh.C)
                                    : Eigen::MatrixXd(zoh.A - L * zoh.C * zoh.A);
    CHECK(eigenvalues(Phi)[0].real() == Approx(0.5).epsilon(1e-9));
    CHECK(eigenvalues(Phi)[1].real() == Approx(0.6).epsilon(1e-9));
    ObserverFeedback controller(zoh, form, L, K, kr, Eigen::Vector2d::Zero(), {"T1", "T2"});
    REQUIRE(controller.command_count() == 2);
    Eigen::Vector2d x(1.0, -1.0);  // K: the observer starts at 0
    Eigen::VectorXd e0;
    Eigen::MatrixXd Phi_k = Eigen::MatrixXd::Identity(2, 2);
    for (int k = 0; k < 40; ++k) {
      const double r = 5.0;  // K
      const Eigen::VectorXd before = controller.estimate();
      const std::vector<double> y{(zoh.C * x)(0)};
      std::vector<double> u(2);
      controller.update_commands(r, y, u);
      const Eigen::VectorXd used =
          form == ObserverForm::predictive ? before : controller.estimate();
      const Eigen::VectorXd e = x - used;
      if (k == 0) e0 = e;
      CHECK((e - Phi_k * e0).norm() <= 1e-9 * e0.norm());
      const Eigen::Vector2d expected = -K * used + kr * r;
      CHECK(u[0] == Approx(expected(0)).margin(1e-9));
      CHECK(u[1] == Approx(expected(1)).margin(1e-9));
      Phi_k = Phi * Phi_k;
      x = zoh.A * x + zoh.B * Eigen::Vector2d(u[0], u[1]);
    }
  }
}
