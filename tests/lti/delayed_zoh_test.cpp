// The sampled model with a computation delay against closed forms: the modified
// z-transform of a first-order lag worked by hand, and the step response of a second-order
// plant with feedthrough, whose samples must be the continuous step response delayed by
// tau (the hold switches to the new command tau after the tick), read just before each
// tick's update.
#include "cosim/lti/delayed_zoh.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "cosim/core/error.hpp"
#include "cosim/lti/discretize.hpp"
#include "cosim/lti/minimal_realization.hpp"
#include "tests/lti/lti_test_support.hpp"

using cosim::StateSpace;
using cosim::test::coefficient_error;
using cosim::test::simulate;
using cosim::test::tf;
using cosim::test::vec;

namespace {

// expm (Pade, ~1e-15 relative) and the recursion's rounding.
constexpr double kClosedForm = 1e-12;

}  // namespace

TEST_CASE("delayed zoh of a/(s+a): P(z) = (b0 z + b1) / (z (z - e^-aT))", "[lti][delay]") {
  // With Gamma(h) = 1 - e^(-a h) for this plant: b0 = Gamma(T - tau) (the new command over
  // the rest of the period), b1 = e^(-a (T - tau)) Gamma(tau) (the old one over the first
  // tau, then decaying). The extra pole at 0 is the held command's state.
  const double a = 3.0, T = 0.1;
  for (const double tau : {0.01, 0.05, 0.099}) {
    INFO("tau = " << tau);
    const double e = std::exp(-a * T);
    const double b0 = 1.0 - std::exp(-a * (T - tau));
    const double b1 = std::exp(-a * (T - tau)) * (1.0 - std::exp(-a * tau));
    const StateSpace d = cosim::delayed_zoh(cosim::to_state_space(tf({a}, {1.0, a})), T, tau);
    CHECK(d.period_s == T);
    REQUIRE(d.states() == 2);
    const cosim::TransferFunction p = cosim::minimal_transfer_function(d);
    CHECK(coefficient_error(p.num, vec({b0, b1})) < kClosedForm);
    CHECK(coefficient_error(p.den, vec({1.0, -e, 0.0})) < kClosedForm);
    // The DC gain stays 1: b0 + b1 = 1 - e.
    CHECK(cosim::dc_gain(p) == Approx(1.0).epsilon(kClosedForm));
  }
}

TEST_CASE("delayed zoh samples the step response delayed by tau, feedthrough included",
          "[lti][delay]") {
  // G(s) = (s + 3) / ((s + 1)(s + 2)) + 0.5. By partial fractions
  // (s + 3)/(s (s + 1)(s + 2)) = 1.5/s - 2/(s + 1) + 0.5/(s + 2), so the step response is
  // 1.5 - 2 e^-t + 0.5 e^-2t, and the feedthrough adds 0.5 for t >= 0.
  const auto step = [](double t) {
    if (t < 0.0) return 0.0;
    return 1.5 - 2.0 * std::exp(-t) + 0.5 * std::exp(-2.0 * t) + 0.5;
  };
  StateSpace plant = cosim::to_state_space(tf({1.0, 3.0}, {1.0, 3.0, 2.0}));
  plant.D(0, 0) = 0.5;
  const double T = 0.2;
  for (const double tau : {0.0, 0.03, 0.15}) {
    INFO("tau = " << tau);
    const StateSpace d = cosim::delayed_zoh(plant, T, tau);
    // The sample at kT reads the hold before the tick's update: u(k-1), so D moves to C.
    REQUIRE(d.states() == 3);
    CHECK(d.D(0, 0) == 0.0);
    const std::vector<double> y = simulate(d, std::vector<double>(30, 1.0));
    for (std::size_t k = 0; k < y.size(); ++k) {
      // The command u = 1 computed at k = 0 reaches the hold at tau; the sample at kT
      // (k >= 1) is the step response at kT - tau, the hold as it was just before kT.
      const double t = static_cast<double>(k) * T - tau;
      CHECK(y[k] == Approx(k == 0 ? 0.0 : step(t)).margin(kClosedForm));
    }
  }
}

TEST_CASE("delayed zoh without a delay and without feedthrough is the plain zoh", "[lti][delay]") {
  const StateSpace plant = cosim::to_state_space(tf({2.0}, {1.0, 3.0, 2.0}));
  const StateSpace d = cosim::delayed_zoh(plant, 0.1, 0.0);
  const StateSpace z = cosim::c2d(plant, 0.1, cosim::DiscretizationMethod::zoh);
  CHECK(d.A == z.A);
  CHECK(d.B == z.B);
  CHECK(d.C == z.C);
  CHECK(d.D == z.D);
}

TEST_CASE("delayed zoh refuses a delay outside 0 <= tau < T and a discrete plant", "[lti][delay]") {
  const StateSpace plant = cosim::to_state_space(tf({1.0}, {1.0, 1.0}));
  CHECK_THROWS_WITH(cosim::delayed_zoh(plant, 0.1, 0.1),
                    Catch::Contains("must be at least 0 and below the period 0.1 s"));
  CHECK_THROWS_WITH(cosim::delayed_zoh(plant, 0.1, -1e-3), Catch::Contains("the delay -0.001 s"));
  CHECK_THROWS_AS(cosim::delayed_zoh(cosim::to_state_space(tf({1.0}, {1.0, -0.5}, 0.1)), 0.1, 0.0),
                  cosim::InputError);
}
