// The property each c2d method promises, checked against continuous responses written in
// closed form: step invariance (zoh), ramp invariance (foh), impulse invariance, frequency
// matching (tustin, prewarp), DC gain and pole mapping (matched); d2c inverts c2d; bad
// requests are refused with a message that says why.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "cosim/core/error.hpp"
#include "cosim/lti/discretize.hpp"
#include "tests/lti/lti_test_support.hpp"

using cosim::DiscretizationMethod;
using cosim::StateSpace;
using cosim::TransferFunction;
using cosim::test::tf;

namespace {

// Underdamped second order wn^2/(s^2 + 2 zeta wn s + wn^2) and its closed-form responses.
constexpr double kWn = 3.0;
constexpr double kZeta = 0.4;
constexpr double kT = 0.05;
const double kWd = kWn * std::sqrt(1.0 - kZeta * kZeta);

TransferFunction second_order() { return tf({kWn * kWn}, {1.0, 2.0 * kZeta * kWn, kWn * kWn}); }

double step_response(double t) {
  const double decay = std::exp(-kZeta * kWn * t);
  return 1.0 - decay * (std::cos(kWd * t) + kZeta * kWn / kWd * std::sin(kWd * t));
}

double impulse_response(double t) {
  return kWn * kWn / kWd * std::exp(-kZeta * kWn * t) * std::sin(kWd * t);
}

// Sampled responses agree with the closed forms to rounding of expm and of the recursion.
constexpr double kSampled = 1e-12;

std::complex<double> continuous_at(double w) { return cosim::evaluate(second_order(), {0.0, w}); }

std::complex<double> discrete_at(const TransferFunction& h, double w) {
  return cosim::evaluate(h, std::polar(1.0, w * h.period_s));
}

}  // namespace

TEST_CASE("zoh is step invariant", "[lti][c2d]") {
  const StateSpace d =
      cosim::c2d(cosim::to_state_space(second_order()), kT, DiscretizationMethod::zoh);
  const std::vector<double> y = cosim::test::simulate(d, std::vector<double>(100, 1.0));
  for (std::size_t k = 0; k < y.size(); ++k) {
    CHECK(y[k] == Approx(step_response(static_cast<double>(k) * kT)).margin(kSampled));
  }
}

TEST_CASE("foh is invariant for piecewise-linear inputs (ramp)", "[lti][c2d]") {
  // Ramp u = t through a/(s+a): y(t) = t - (1 - e^(-a t))/a.
  const double a = 2.0;
  const StateSpace d =
      cosim::c2d(cosim::to_state_space(tf({a}, {1.0, a})), kT, DiscretizationMethod::foh);
  std::vector<double> u;
  for (int k = 0; k < 100; ++k) u.push_back(k * kT);
  const std::vector<double> y = cosim::test::simulate(d, u);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double t = u[k];
    CHECK(y[k] == Approx(t - (1.0 - std::exp(-a * t)) / a).margin(kSampled));
  }
}

TEST_CASE("impulse invariant: h_d[k] = T h(kT)", "[lti][c2d]") {
  const StateSpace d =
      cosim::c2d(cosim::to_state_space(second_order()), kT, DiscretizationMethod::impulse);
  std::vector<double> pulse(100, 0.0);
  pulse[0] = 1.0;
  const std::vector<double> y = cosim::test::simulate(d, pulse);
  for (std::size_t k = 0; k < y.size(); ++k) {
    CHECK(y[k] == Approx(kT * impulse_response(static_cast<double>(k) * kT)).margin(kSampled));
  }
  CHECK_THROWS_WITH(cosim::c2d(tf({1.0, 0.0}, {1.0, 1.0}), kT, DiscretizationMethod::impulse),
                    Catch::Contains("direct feedthrough"));
}

TEST_CASE("tustin maps frequency w to the continuous (2/T) tan(wT/2); prewarp is exact at w0",
          "[lti][c2d]") {
  // Both are identities of the substitution; evaluation rounding is ~1e-15.
  const TransferFunction tustin = cosim::c2d(second_order(), kT, DiscretizationMethod::tustin);
  for (const double w : {0.5, 3.0, 20.0, 60.0}) {
    const std::complex<double> expected = continuous_at(2.0 / kT * std::tan(w * kT / 2.0));
    CHECK(std::abs(discrete_at(tustin, w) - expected) < 1e-12 * std::abs(expected));
  }
  for (const double w0 : {3.0, 30.0, 60.0}) {
    const TransferFunction prewarped =
        cosim::c2d(second_order(), kT, DiscretizationMethod::tustin_prewarp, w0);
    const std::complex<double> expected = continuous_at(w0);
    CHECK(std::abs(discrete_at(prewarped, w0) - expected) < 1e-12 * std::abs(expected));
  }
}

TEST_CASE("matched maps poles by exp(sT) and keeps the DC gain", "[lti][c2d]") {
  // (s + 4)/(s + 1)/(s^2 + 2 zeta wn s + wn^2) * wn^2: DC gain 4 by hand.
  const TransferFunction h = cosim::series(tf({1.0, 4.0}, {1.0, 1.0}), second_order());
  const TransferFunction m = cosim::c2d(h, kT, DiscretizationMethod::matched);
  CHECK(cosim::dc_gain(m) == Approx(4.0).epsilon(1e-12));
  const std::complex<double> pole(-kZeta * kWn, kWd);
  CHECK(std::abs(cosim::evaluate(TransferFunction{m.den, cosim::test::vec({1.0}), kT},
                                 std::exp(pole * kT))) < 1e-12);
  CHECK(std::abs(cosim::poly_evaluate(m.num, std::exp(-4.0 * kT))) < 1e-12);
  CHECK(std::abs(cosim::poly_evaluate(m.num, -1.0)) < 1e-12);  // one zero at infinity -> -1
}

TEST_CASE("d2c inverts c2d for zoh and tustin", "[lti][d2c]") {
  const StateSpace c = cosim::to_state_space(second_order());
  for (const auto method : {DiscretizationMethod::zoh, DiscretizationMethod::tustin}) {
    INFO(cosim::to_string(method));
    const StateSpace back = cosim::d2c(cosim::c2d(c, kT, method), method);
    CHECK(back.period_s == 0.0);
    // Same state coordinates both ways; log/expm and the LU solves round to ~1e-13.
    CHECK((back.A - c.A).norm() < 1e-10 * c.A.norm());
    CHECK((back.B - c.B).norm() < 1e-10);
    CHECK((back.C - c.C).norm() < 1e-10 * c.C.norm());
    CHECK((back.D - c.D).norm() < 1e-10);
    const TransferFunction tf_back = cosim::d2c(cosim::c2d(second_order(), kT, method), method);
    CHECK(cosim::test::coefficient_error(tf_back.den, second_order().den) < 1e-10);
    CHECK(cosim::test::coefficient_error(tf_back.num, second_order().num) < 1e-10);
  }
  CHECK_THROWS_WITH(cosim::d2c(c, DiscretizationMethod::zoh), Catch::Contains("continuous"));
  CHECK_THROWS_WITH(
      cosim::d2c(cosim::c2d(c, kT, DiscretizationMethod::zoh), DiscretizationMethod::matched),
      Catch::Contains("only zoh and tustin"));
  // z = -0.5 is the zoh image of no real continuous pole.
  const StateSpace negative{Eigen::MatrixXd::Constant(1, 1, -0.5), Eigen::MatrixXd::Ones(1, 1),
                            Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1), kT};
  CHECK_THROWS_WITH(cosim::d2c(negative, DiscretizationMethod::zoh),
                    Catch::Contains("negative real axis"));
}

TEST_CASE("bad c2d requests are refused with the reason", "[lti][c2d]") {
  const TransferFunction h = second_order();
  CHECK_THROWS_WITH(cosim::c2d(h, 0.0, DiscretizationMethod::zoh),
                    Catch::Contains("sample period must be positive"));
  CHECK_THROWS_WITH(cosim::c2d(cosim::to_state_space(h), -0.1, DiscretizationMethod::tustin),
                    Catch::Contains("sample period must be positive"));
  CHECK_THROWS_WITH(
      cosim::c2d(cosim::c2d(h, kT, DiscretizationMethod::zoh), kT, DiscretizationMethod::zoh),
      Catch::Contains("already discrete"));
  // Nyquist is pi/T = 62.8 rad/s: w0 T/2 must stay below pi/2.
  CHECK_THROWS_WITH(cosim::c2d(h, kT, DiscretizationMethod::tustin_prewarp, std::numbers::pi / kT),
                    Catch::Contains("prewarp frequency must be in (0, pi/T)"));
  CHECK_THROWS_WITH(cosim::c2d(h, kT, DiscretizationMethod::tustin_prewarp, 0.0),
                    Catch::Contains("prewarp frequency must be in (0, pi/T)"));
  CHECK_THROWS_WITH(cosim::c2d(h, kT, DiscretizationMethod::tustin, 10.0),
                    Catch::Contains("only used by the 'prewarp' method"));
}

TEST_CASE("method names parse and print", "[lti][c2d]") {
  for (const auto* name : {"zoh", "foh", "impulse", "tustin", "prewarp", "forward_euler",
                           "backward_euler", "matched"}) {
    CHECK(cosim::to_string(cosim::parse_discretization_method(name)) == name);
  }
  CHECK(cosim::parse_discretization_method("prewarp") == DiscretizationMethod::tustin_prewarp);
  CHECK_THROWS_WITH(cosim::parse_discretization_method("bilinear"),
                    Catch::Contains("unknown discretization method 'bilinear'") &&
                        Catch::Contains("valid: zoh, foh, impulse, tustin, prewarp"));
}
