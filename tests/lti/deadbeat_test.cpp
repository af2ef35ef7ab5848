// Deadbeat design against the seed (docs/seed-cases.md case 2, seed-references.json
// "discrete"/"C3_deadbeat") and designs worked by hand.
#include "cosim/lti/deadbeat.hpp"

#include <catch2/catch.hpp>

#include "cosim/core/error.hpp"
#include "cosim/lti/cancel_common_roots.hpp"
#include "cosim/lti/discrete_response.hpp"
#include "tests/lti/lti_test_support.hpp"
#include "tests/seed_references.hpp"

using Catch::Contains;
using namespace cosim;
using namespace cosim::test;

namespace {

// Products and sums of short decimals (0.9, 0.09): a few ulps of the coefficients.
constexpr double kCoefficients = 1e-14;
// Step responses from an 11-step recursion of such coefficients: the seed's own values carry
// ~6e-16 of rounding (0.9999999999999994).
constexpr double kSequence = 1e-13;

const nlohmann::json& deadbeat_seed() {
  return cosim::test::seed_references()["discrete"]["C3_deadbeat"];
}

void check_step_response(const TransferFunction& t, const nlohmann::json& expected) {
  const std::vector<double> y =
      cosim::forced_response_sequence(t, DiscreteInput::step(), static_cast<int>(expected.size()));
  for (std::size_t k = 0; k < y.size(); ++k) {
    INFO("k = " << k);
    CHECK(std::abs(y[k] - expected[k].get<double>()) <= kSequence);
  }
}

}  // namespace

TEST_CASE("P = 1/(z - 0.9): C = 0.9 and the deadbeat C = (z - 0.9)/(z - 1)", "[lti][deadbeat]") {
  const TransferFunction p = tf({1.0}, {1.0, -0.9}, 1.0);
  // The proportional controller of the seed: y(k) = 0.9 r(k-1).
  const TransferFunction t_const = cosim::unity_feedback(cosim::series(tf({0.9}, {1.0}, 1.0), p));
  const auto& seed_const = deadbeat_seed()["P1_C_const"];
  CHECK(cosim::test::coefficient_error(t_const.num, json_vector(seed_const["T_num"])) <=
        kCoefficients);
  CHECK(cosim::test::coefficient_error(t_const.den, json_vector(seed_const["T_den"])) <=
        kCoefficients);
  check_step_response(t_const, seed_const["y_step_k0_10"]);

  // W = 1/z: y(k) = r(k-1).
  const cosim::DeadbeatDesign design = cosim::design_deadbeat(p, tf({1.0}, {1.0, 0.0}, 1.0));
  CHECK(cosim::test::coefficient_error(design.controller.num, vec({1.0, -0.9})) <= kCoefficients);
  CHECK(cosim::test::coefficient_error(design.controller.den, vec({1.0, -1.0})) <= kCoefficients);
  const auto& seed_pi = deadbeat_seed()["P1_C_pi"];
  CHECK(cosim::test::coefficient_error(design.closed_loop.num, json_vector(seed_pi["T_num"])) <=
        kCoefficients);
  CHECK(cosim::test::coefficient_error(design.closed_loop.den, json_vector(seed_pi["T_den"])) <=
        kCoefficients);
  check_step_response(design.closed_loop, seed_pi["y_step_k0_10"]);
  // In closed form: the mode 0.9^k has a zero coefficient (cancelled), the output is the
  // step one sample late.
  CHECK(cosim::format_response(cosim::forced_response(design.closed_loop, DiscreteInput::step())) ==
        "y(k) = -1 * delta(k) + 1");
}

TEST_CASE("P = 1/(z^2 - z + 0.09): W = z^-2 exists, W = z^-1 does not", "[lti][deadbeat]") {
  // y(k) - y(k-1) + 0.09 y(k-2) = u(k-2): two samples of delay.
  const TransferFunction p = tf({1.0}, {1.0, -1.0, 0.09}, 1.0);
  const cosim::DeadbeatDesign design = cosim::design_deadbeat(p, tf({1.0}, {1.0, 0.0, 0.0}, 1.0));
  const auto& seed = deadbeat_seed()["P2"];
  // C = (z^2 - z + 0.09)/(z^2 - 1).
  CHECK(cosim::test::coefficient_error(design.controller.num, json_vector(seed["C_num"])) <=
        kCoefficients);
  CHECK(cosim::test::coefficient_error(design.controller.den, json_vector(seed["C_den"])) <=
        kCoefficients);
  CHECK(cosim::test::coefficient_error(design.closed_loop.num, json_vector(seed["T_num_monic"])) <=
        kCoefficients);
  CHECK(cosim::test::coefficient_error(design.closed_loop.den, json_vector(seed["T_den_monic"])) <=
        kCoefficients);
  check_step_response(design.closed_loop, seed["y_step_k0_10"]);
  // The control signal r -> u is C/(1 + C P).
  check_step_response(cosim::feedback(design.controller, p), seed["u_step_k0_10"]);
  // Once the stable plant poles 0.9 and 0.1 are cancelled the loop is exactly W.
  const TransferFunction reduced = cosim::cancel_common_roots(design.closed_loop).reduced;
  CHECK(cosim::test::coefficient_error(reduced.num, vec({1.0})) <= 1e-12);
  CHECK(cosim::test::coefficient_error(reduced.den, vec({1.0, 0.0, 0.0})) <= 1e-12);

  CHECK_THROWS_MATCHES(cosim::design_deadbeat(p, tf({1.0}, {1.0, 0.0}, 1.0)), cosim::InputError,
                       Catch::Message("deadbeat design: W has relative degree 1 but the plant "
                                      "delays by 2 samples: the controller would need future "
                                      "errors"));
}

TEST_CASE("an unstable plant pole must be a zero of 1 - W", "[lti][deadbeat]") {
  const TransferFunction p = tf({1.0}, {1.0, -2.0}, 1.0);
  // W = 1/z gives C = (z - 2)/(z - 1), which cancels the plant pole 2.
  CHECK_THROWS_WITH(cosim::design_deadbeat(p, tf({1.0}, {1.0, 0.0}, 1.0)),
                    Contains("cancel the plant pole 2") && Contains("1 - W vanishes"));
  // W = (3z - 2)/z^2 has W(1) = 1 and W(2) = 1 (worked by hand), so 1 - W = (z-1)(z-2)/z^2
  // and C = (3z - 2)(z - 2)/((z - 1)(z - 2)) = (3z - 2)/(z - 1) after the cancellation.
  const cosim::DeadbeatDesign design =
      cosim::design_deadbeat(p, tf({3.0, -2.0}, {1.0, 0.0, 0.0}, 1.0));
  // The cancelled double-checked root comes from companion eigenvalues: 1e-12.
  CHECK(cosim::test::coefficient_error(design.controller.num, vec({3.0, -2.0})) <= 1e-12);
  CHECK(cosim::test::coefficient_error(design.controller.den, vec({1.0, -1.0})) <= 1e-12);
  CHECK(cosim::test::coefficient_error(design.closed_loop.den, vec({1.0, 0.0, 0.0})) <= 1e-12);
}

TEST_CASE("an unstable plant zero must be a zero of W", "[lti][deadbeat]") {
  // P = (z - 1.5)/(z (z - 0.5)), W = 1/z: C = z (z - 0.5)/((z - 1.5)(z - 1)).
  const TransferFunction p = tf({1.0, -1.5}, {1.0, -0.5, 0.0}, 1.0);
  CHECK_THROWS_WITH(cosim::design_deadbeat(p, tf({1.0}, {1.0, 0.0}, 1.0)),
                    Contains("cancel the plant zero 1.5") && Contains("W vanishes"));
}

TEST_CASE("deadbeat design refuses impossible requests", "[lti][deadbeat]") {
  const TransferFunction p = tf({1.0}, {1.0, -0.9}, 1.0);
  // A plant without delay, P = z/(z - 0.9), admits W of relative degree 0, but not W = 1,
  // and W = (z + 0.5)/(z + 0.2) with W(infinity) = 1 leaves 1 - W = -0.3/(z + 0.2) strictly
  // proper, so C = (z + 0.5)(z - 0.9)/(-0.3 z) is improper.
  const TransferFunction no_delay = tf({1.0, 0.0}, {1.0, -0.9}, 1.0);
  CHECK_THROWS_WITH(cosim::design_deadbeat(no_delay, tf({1.0}, {1.0}, 1.0)), Contains("W = 1"));
  CHECK_THROWS_WITH(cosim::design_deadbeat(no_delay, tf({1.0, 0.5}, {1.0, 0.2}, 1.0)),
                    Contains("controller C = W/(P (1 - W)) is improper"));
  CHECK_THROWS_WITH(cosim::design_deadbeat(p, tf({0.0}, {1.0}, 1.0)), Contains("W = 0"));
  CHECK_THROWS_WITH(cosim::design_deadbeat(p, tf({1.0}, {1.0, 0.0}, 0.5)),
                    Contains("different periods"));
  CHECK_THROWS_WITH(cosim::design_deadbeat(tf({1.0}, {1.0, 1.0}), tf({1.0}, {1.0, 0.0}, 1.0)),
                    Contains("continuous"));
  CHECK_THROWS_WITH(cosim::design_deadbeat(p, tf({1.0, 0.0, 0.0}, {1.0, 0.0}, 1.0)),
                    Contains("improper"));
}
