// The minimal realization against systems whose controllable and observable part is known
// by construction: decoupled modes, the DC motor with its rotor angle, the same hidden by an
// orthogonal change of coordinates, and a pole-zero pair 1e-7 apart that is a real part of
// the system (a root-matching cancellation would remove it, the staircase must not); and
// the modes it leaves out (minimal_split), known the same way.
#include "cosim/lti/minimal_realization.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/lti/lti_test_support.hpp"

using cosim::StateSpace;
using cosim::TransferFunction;
using cosim::test::coefficient_error;
using cosim::test::tf;
using cosim::test::vec;

namespace {

// Rounding of the orthogonal reductions and of det(sI - A).
constexpr double kRounding = 1e-12;

// The largest relative difference of two transfer matrices at a few points off the axes.
double response_difference(const StateSpace& a, const StateSpace& b) {
  double worst = 0.0;
  for (const std::complex<double> s : {std::complex<double>(0.3, 1.1), {-0.7, 2.5}, {2.0, -0.4}}) {
    const auto at = [&](const StateSpace& m) {
      const Eigen::MatrixXcd sI_A =
          s * Eigen::MatrixXcd::Identity(m.states(), m.states()) - m.A.cast<std::complex<double>>();
      return Eigen::MatrixXcd(m.C.cast<std::complex<double>>() *
                                  sI_A.partialPivLu().solve(m.B.cast<std::complex<double>>()) +
                              m.D.cast<std::complex<double>>());
    };
    const Eigen::MatrixXcd ga = at(a), gb = at(b);
    worst = std::max(worst, (ga - gb).norm() / gb.norm());
  }
  return worst;
}

}  // namespace

TEST_CASE("minimal realization keeps the mode both driven and seen", "[lti][minimal]") {
  // Modes -1 (driven, seen), -2 (not driven), -3 (not seen): G(s) = 2 / (s + 1).
  const StateSpace ss{Eigen::Vector3d(-1.0, -2.0, -3.0).asDiagonal(),
                      Eigen::Vector3d(2.0, 0.0, 1.0), Eigen::RowVector3d(1.0, 1.0, 0.0),
                      Eigen::MatrixXd::Zero(1, 1)};
  const StateSpace m = cosim::minimal_realization(ss);
  REQUIRE(m.states() == 1);
  CHECK(m.A(0, 0) == Approx(-1.0).epsilon(kRounding));
  CHECK(m.C(0, 0) * m.B(0, 0) == Approx(2.0).epsilon(kRounding));
  const TransferFunction g = cosim::minimal_transfer_function(ss);
  CHECK(coefficient_error(g.num, vec({2.0})) < kRounding);
  CHECK(coefficient_error(g.den, vec({1.0, 1.0})) < kRounding);
}

TEST_CASE("minimal realization of the DC motor from v to the speed leaves the angle out",
          "[lti][minimal]") {
  // x = [i, w, theta]: L i' = v - R i - k w, J w' = k i - b w, theta' = w; y = w.
  // Gv = (k / (L J)) / (s^2 + (R/L + b/J) s + (R b + k^2) / (L J)), DC gain k / (R b + k^2).
  const double R = 10.0, L = 8.0e-3, k = 0.05, J = 3.5e-7, b = 1.0e-4;
  Eigen::Matrix3d A;
  A << -R / L, -k / L, 0.0, k / J, -b / J, 0.0, 0.0, 1.0, 0.0;
  const StateSpace motor{A, Eigen::Vector3d(1.0 / L, 0.0, 0.0), Eigen::RowVector3d(0.0, 1.0, 0.0),
                         Eigen::MatrixXd::Zero(1, 1)};
  const StateSpace m = cosim::minimal_realization(motor);
  REQUIRE(m.states() == 2);
  CHECK(cosim::dc_gain(m)(0, 0) == Approx(k / (R * b + k * k)).epsilon(kRounding));
  CHECK(cosim::dc_gain(m)(0, 0) == Approx(14.2857).epsilon(1e-5));  // the seed's 14.29
  const TransferFunction g = cosim::minimal_transfer_function(motor);
  CHECK(coefficient_error(g.num, vec({k / (L * J)})) < kRounding);
  CHECK(coefficient_error(g.den, vec({1.0, R / L + b / J, (R * b + k * k) / (L * J)})) < kRounding);
  // The angle as the output: every state is seen, and the integrator is a pole at 0.
  StateSpace angle = motor;
  angle.C = Eigen::RowVector3d(0.0, 0.0, 1.0);
  CHECK(cosim::minimal_realization(angle).states() == 3);
}

TEST_CASE("minimal realization finds hidden modes in rotated coordinates, MIMO too",
          "[lti][minimal]") {
  // Two inputs, two outputs; modes -1, -2 driven and seen, -4 driven but not seen, -5 seen
  // but not driven; then x = Q xi with Q orthogonal mixes every state with every other.
  Eigen::Matrix4d A = Eigen::Vector4d(-1.0, -2.0, -4.0, -5.0).asDiagonal();
  A(0, 1) = 0.5;  // a coupling inside the minimal part
  Eigen::Matrix<double, 4, 2> B;
  B << 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0;
  Eigen::Matrix<double, 2, 4> C;
  C << 1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 2.0;
  const Eigen::Matrix2d D = (Eigen::Matrix2d() << 0.0, 0.1, 0.0, 0.0).finished();
  const StateSpace plain{A, B, C, D};
  const Eigen::Matrix4d Q =
      Eigen::HouseholderQR<Eigen::Matrix4d>(
          (Eigen::Matrix4d() << 1, 2, 0, 1, -1, 1, 3, 0, 2, 0, 1, 1, 0, 1, -2, 3).finished())
          .householderQ();
  const StateSpace rotated{Q.transpose() * A * Q, Q.transpose() * B, C * Q, D};
  for (const StateSpace* ss : {&plain, &rotated}) {
    const StateSpace m = cosim::minimal_realization(*ss);
    REQUIRE(m.states() == 2);
    CHECK(response_difference(m, plain) < kRounding);
    const Eigen::VectorXcd eig = m.A.eigenvalues();
    CHECK(std::min(eig[0].real(), eig[1].real()) == Approx(-2.0).epsilon(kRounding));
    CHECK(std::max(eig[0].real(), eig[1].real()) == Approx(-1.0).epsilon(kRounding));
  }
}

TEST_CASE("minimal realization keeps a close but real pole-zero pair, and a minimal model",
          "[lti][minimal]") {
  // (s + 1 + 1e-7) / ((s + 1)(s + 2)) in controllable canonical form is minimal: the zero
  // is 1e-7 from the pole, within a root-matching tolerance of 1e-6, yet both are there.
  const TransferFunction h = tf({1.0, 1.0 + 1e-7}, {1.0, 3.0, 2.0});
  const StateSpace ss = cosim::to_state_space(h);
  const StateSpace m = cosim::minimal_realization(ss);
  // Minimal already: the model as given, entry for entry.
  CHECK(m.A == ss.A);
  CHECK(m.B == ss.B);
  CHECK(m.C == ss.C);
  const TransferFunction g = cosim::minimal_transfer_function(ss);
  CHECK(coefficient_error(g.num, h.num) < kRounding);
  CHECK(coefficient_error(g.den, h.den) < kRounding);
}

TEST_CASE("hidden modes are the eigenvalues the minimal realization leaves out", "[lti][minimal]") {
  const auto sorted_real = [](cosim::Roots r) {
    std::vector<double> re;
    for (const auto& m : r) {
      CHECK(std::abs(m.imag()) < kRounding);
      re.push_back(m.real());
    }
    std::sort(re.begin(), re.end());
    return re;
  };
  // Modes -1 (driven, seen), -2 (not driven), +0.5 (driven, not seen), +0.7 (neither):
  // diagonal, so each mode's coupling is its entry of B and C.
  const StateSpace ss{Eigen::Vector4d(-1.0, -2.0, 0.5, 0.7).asDiagonal(),
                      Eigen::Vector4d(2.0, 0.0, 1.0, 0.0), Eigen::RowVector4d(1.0, 1.0, 0.0, 0.0),
                      Eigen::MatrixXd::Zero(1, 1)};
  const std::vector<double> hidden = sorted_real(cosim::minimal_split(ss).hidden);
  REQUIRE(hidden.size() == 3);
  CHECK(hidden[0] == Approx(-2.0).epsilon(kRounding));
  CHECK(hidden[1] == Approx(0.5).epsilon(kRounding));
  CHECK(hidden[2] == Approx(0.7).epsilon(kRounding));
  const std::vector<double> growing = sorted_real(cosim::minimal_split(ss).growing);
  REQUIRE(growing.size() == 2);
  CHECK(growing[0] == Approx(0.5).epsilon(kRounding));
  CHECK(growing[1] == Approx(0.7).epsilon(kRounding));

  // The same hidden by an orthogonal change of coordinates x = Q x': A' = Q' A Q.
  const Eigen::Matrix4d Q =
      Eigen::HouseholderQR<Eigen::Matrix4d>(
          (Eigen::Matrix4d() << 1, 2, 0, 1, 0, 1, 3, 1, 2, 0, 1, 1, 1, 1, 1, 4).finished())
          .householderQ();
  const StateSpace rotated{Q.transpose() * ss.A * Q, Q.transpose() * ss.B, ss.C * Q, ss.D};
  const std::vector<double> growing_rotated = sorted_real(cosim::minimal_split(rotated).growing);
  REQUIRE(growing_rotated.size() == 2);
  CHECK(growing_rotated[0] == Approx(0.5).epsilon(1e-9));
  CHECK(growing_rotated[1] == Approx(0.7).epsilon(1e-9));

  // Discrete: the same modes through exp(s T), growing where |z| > 1.
  const double T = 0.1;
  const StateSpace discrete{
      Eigen::Vector4d(std::exp(-T), std::exp(-2 * T), std::exp(0.5 * T), std::exp(0.7 * T))
          .asDiagonal(),
      ss.B, ss.C, ss.D, T};
  const std::vector<double> growing_z = sorted_real(cosim::minimal_split(discrete).growing);
  REQUIRE(growing_z.size() == 2);
  CHECK(growing_z[0] == Approx(std::exp(0.5 * T)).epsilon(kRounding));
  CHECK(growing_z[1] == Approx(std::exp(0.7 * T)).epsilon(kRounding));
}

TEST_CASE("a rotor angle hidden under a speed output is a hidden mode at 0 that does not grow",
          "[lti][minimal]") {
  // The DC motor of the case above, rotated so that the angle's exact 0 becomes rounding.
  const double R = 10.0, L = 8.0e-3, k = 0.05, J = 3.5e-7, b = 1.0e-4;
  Eigen::Matrix3d A;
  A << -R / L, -k / L, 0.0, k / J, -b / J, 0.0, 0.0, 1.0, 0.0;
  const Eigen::Matrix3d Q = Eigen::HouseholderQR<Eigen::Matrix3d>(
                                (Eigen::Matrix3d() << 2, 1, 0, 1, 3, 1, 0, 1, 2).finished())
                                .householderQ();
  const StateSpace motor{Q.transpose() * A * Q, Q.transpose() * Eigen::Vector3d(1.0 / L, 0, 0),
                         Eigen::RowVector3d(0.0, 1.0, 0.0) * Q, Eigen::MatrixXd::Zero(1, 1)};
  const cosim::MinimalSplit split = cosim::minimal_split(motor);
  CHECK(split.minimal.states() == 2);
  const cosim::Roots& hidden = split.hidden;
  REQUIRE(hidden.size() == 1);
  CHECK(std::abs(hidden[0]) < 1e-6 * A.norm());
  CHECK(split.growing.empty());
  // A model that is minimal hides nothing.
  StateSpace angle = motor;
  angle.C = Eigen::RowVector3d(0.0, 0.0, 1.0) * Q;
  CHECK(cosim::minimal_split(angle).hidden.empty());
}
