// Frequency response and margins against closed forms and the seed DC-motor loop.
#include "cosim/lti/frequency_response.hpp"

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "cosim/lti/stability_margins.hpp"
#include "tests/lti/lti_test_support.hpp"
#include "tests/seed_references.hpp"

using cosim::TransferFunction;
using cosim::test::tf;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
// Evaluating short polynomials and atan: a few ulps.
constexpr double kEvaluation = 1e-12;
// Crossovers are bisected to 1e-14 relative in w; margins at them follow to ~1e-12.
constexpr double kRefined = 1e-9;

}  // namespace

TEST_CASE("logspace follows numpy's convention", "[lti][freq]") {
  const std::vector<double> w = cosim::logspace(-1.0, 2.0, 4);
  REQUIRE(w.size() == 4);
  CHECK(w[0] == Approx(0.1).epsilon(1e-15));
  CHECK(w[1] == Approx(1.0).epsilon(1e-15));
  CHECK(w[3] == Approx(100.0).epsilon(1e-15));
  CHECK_THROWS_WITH(cosim::logspace(1.0, 1.0, 10), Catch::Contains("last decade > first"));
}

TEST_CASE("continuous response: 1/(s+1) and the unwrapped phase of 1/s^3", "[lti][freq]") {
  const std::vector<double> w{0.01, 1.0, 100.0};
  const cosim::FrequencyResponse r = cosim::frequency_response(tf({1.0}, {1.0, 1.0}), w);
  for (std::size_t i = 0; i < w.size(); ++i) {
    CHECK(r.magnitude[i] == Approx(1.0 / std::sqrt(1.0 + w[i] * w[i])).epsilon(kEvaluation));
    CHECK(r.magnitude_db[i] == Approx(-10.0 * std::log10(1.0 + w[i] * w[i])).margin(kEvaluation));
    CHECK(r.phase_deg[i] == Approx(-std::atan(w[i]) * kDeg).margin(kEvaluation));
  }
  // 1/s^3 is -270 deg at every frequency, not +90.
  const cosim::FrequencyResponse cube =
      cosim::frequency_response(tf({1.0}, {1.0, 0.0, 0.0, 0.0}), w);
  for (const double p : cube.phase_deg) CHECK(p == Approx(-270.0).margin(kEvaluation));
  // 1/(s+1)^4 passes -180 deg at w = 1 continuously: -4 atan(w), e.g. -4*atan(10) at w=10.
  const cosim::FrequencyResponse quad =
      cosim::frequency_response(tf({1.0}, {1.0, 4.0, 6.0, 4.0, 1.0}), {10.0});
  CHECK(quad.phase_deg[0] == Approx(-4.0 * std::atan(10.0) * kDeg).margin(kEvaluation));
}

TEST_CASE("discrete response evaluates at z = exp(j w T)", "[lti][freq]") {
  // 0.5/(z - 0.5): at theta = w T, |H| = 0.5/|e^(j theta) - 0.5|, phase -arg(e^(j theta) - 0.5).
  const double T = 0.1;
  const double w = 12.0;
  const std::complex<double> z = std::polar(1.0, w * T);
  const cosim::FrequencyResponse r = cosim::frequency_response(tf({0.5}, {1.0, -0.5}, T), {w});
  CHECK(r.magnitude[0] == Approx(0.5 / std::abs(z - 0.5)).epsilon(kEvaluation));
  CHECK(r.phase_deg[0] == Approx(-std::arg(z - 0.5) * kDeg).margin(kEvaluation));
}

TEST_CASE("margins of K/(s+1)^3: GM = 8/K at w = sqrt(3)", "[lti][margins]") {
  // Phase -3 atan(w) = -180 at w = sqrt(3), where |L| = K/2^3. |L| = 1 at
  // w = sqrt(K^(2/3) - 1), PM = 180 - 3 atan(w).
  const double K = 4.0;
  const cosim::StabilityMargins m = cosim::stability_margins(tf({K}, {1.0, 3.0, 3.0, 1.0}));
  REQUIRE(m.gain_margin);
  CHECK(*m.gain_margin == Approx(8.0 / K).epsilon(kRefined));
  CHECK(*m.gain_margin_db == Approx(20.0 * std::log10(8.0 / K)).epsilon(kRefined));
  CHECK(*m.phase_crossover_rad_s == Approx(std::sqrt(3.0)).epsilon(kRefined));
  const double wgc = std::sqrt(std::pow(K, 2.0 / 3.0) - 1.0);
  REQUIRE(m.phase_margin_deg);
  CHECK(*m.gain_crossover_rad_s == Approx(wgc).epsilon(kRefined));
  CHECK(*m.phase_margin_deg == Approx(180.0 - 3.0 * std::atan(wgc) * kDeg).epsilon(kRefined));
}

TEST_CASE("margins of K/(s(s+1)): closed-form PM, no phase crossover", "[lti][margins]") {
  // K = w sqrt(1 + w^2) at crossover: w^2 = (sqrt(1 + 4 K^2) - 1)/2; PM = 90 - atan(w).
  // The phase -90 - atan(w) stays above -180, so the gain margin does not exist.
  const double K = 2.0;
  const cosim::StabilityMargins m = cosim::stability_margins(tf({K}, {1.0, 1.0, 0.0}));
  const double wgc = std::sqrt((std::sqrt(1.0 + 4.0 * K * K) - 1.0) / 2.0);
  REQUIRE(m.gain_crossover_rad_s);
  CHECK(*m.gain_crossover_rad_s == Approx(wgc).epsilon(kRefined));
  CHECK(*m.phase_margin_deg == Approx(90.0 - std::atan(wgc) * kDeg).epsilon(kRefined));
  CHECK_FALSE(m.gain_margin);
  CHECK_FALSE(m.phase_crossover_rad_s);
}

TEST_CASE("discrete margins: K/(z(z-1)) and a phase crossover at Nyquist", "[lti][margins]") {
  // On z = e^(j th): |z - 1| = 2 sin(th/2), arg(z - 1) = (pi + th)/2, so
  // |L| = K/(2 sin(th/2)) and phase = -th - (pi + th)/2. Phase -180 at th = pi/3 where
  // |L| = K: GM = 1/K. |L| = 1 at th = 2 asin(K/2): PM = 90 - 1.5 th (deg).
  const double K = 0.5;
  const double T = 0.1;
  const cosim::StabilityMargins m = cosim::stability_margins(tf({K}, {1.0, -1.0, 0.0}, T));
  REQUIRE(m.gain_margin);
  CHECK(*m.gain_margin == Approx(1.0 / K).epsilon(kRefined));
  CHECK(*m.phase_crossover_rad_s == Approx(std::numbers::pi / (3.0 * T)).epsilon(kRefined));
  const double th = 2.0 * std::asin(K / 2.0);
  REQUIRE(m.phase_margin_deg);
  CHECK(*m.gain_crossover_rad_s == Approx(th / T).epsilon(kRefined));
  CHECK(*m.phase_margin_deg == Approx(90.0 - 1.5 * th * kDeg).epsilon(kRefined));

  // L = 0.5/z: |L| = 0.5 everywhere (no gain crossover), phase -w T reaches -180 exactly at
  // Nyquist w = pi/T: GM = 2 there.
  const cosim::StabilityMargins delay = cosim::stability_margins(tf({0.5}, {1.0, 0.0}, T));
  CHECK_FALSE(delay.phase_margin_deg);
  REQUIRE(delay.gain_margin);
  CHECK(*delay.gain_margin == Approx(2.0).epsilon(kEvaluation));
  CHECK(*delay.phase_crossover_rad_s == Approx(std::numbers::pi / T).epsilon(kEvaluation));
}

TEST_CASE("seed DC-motor speed loop margins (scipy/Octave)", "[lti][margins][seed]") {
  const auto& dc = cosim::test::seed_references()["dc_motor"];
  using cosim::test::json_vector;
  const TransferFunction controller = cosim::make_transfer_function(
      json_vector(dc["controller_s"]["num"]), json_vector(dc["controller_s"]["den"]));
  const TransferFunction plant = cosim::make_transfer_function(
      json_vector(dc["plant"]["Gv_num_monic"]), json_vector(dc["plant"]["Gv_den_monic"]));
  const cosim::StabilityMargins m = cosim::stability_margins(cosim::series(controller, plant));
  const auto& ref = dc["closed_loop_continuous"]["margins"];
  // The references agree among themselves to 1e-6 relative (tests/data/README.md).
  REQUIRE(m.gain_crossover_rad_s);
  CHECK(*m.gain_crossover_rad_s == Approx(ref["gain_crossover_w"].get<double>()).epsilon(1e-6));
  CHECK(*m.phase_margin_deg == Approx(ref["phase_margin_deg"].get<double>()).epsilon(1e-6));
  CHECK(ref["phase_crossover_w"].is_null());
  CHECK_FALSE(m.phase_crossover_rad_s);
  CHECK_FALSE(m.gain_margin);
}
