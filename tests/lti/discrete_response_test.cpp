// Closed-form discrete responses against the seed (docs/seed-cases.md case 2, seed-references.json
// "discrete"), against the recursion of the difference equation (the definition), and
// against closed forms worked here.
#include "cosim/lti/discrete_response.hpp"

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "cosim/core/error.hpp"
#include "cosim/lti/difference_equation.hpp"
#include "cosim/lti/state_space_response.hpp"
#include "tests/lti/lti_test_support.hpp"
#include "tests/seed_references.hpp"

using Catch::Contains;
using namespace cosim;
using namespace cosim::test;

namespace {

// Residues of these small exact-coefficient systems carry ~1e-15 relative rounding.
constexpr double kResidue = 1e-12;
// Closed form vs recursion for k = 0..20 (the brief's requirement): the modes are summed
// with values up to ~1e6 (2^20) in case C2, so that comparison is relative to |y|.
constexpr double kClosedFormVsRecursion = 1e-12;
constexpr int kSamples = 21;

const nlohmann::json& discrete_seed() { return cosim::test::seed_references()["discrete"]; }

const cosim::Mode& find_mode(const ModalResponse& r, double pole, int k_power) {
  for (const cosim::Mode& mode : r.modes) {
    if (std::abs(mode.pole - pole) < 1e-9 && mode.k_power == k_power) return mode;
  }
  FAIL("no mode with pole " << pole << " and power " << k_power);
  return r.modes.front();
}

void check_against_recursion(const ModalResponse& closed, const std::vector<double>& recursion) {
  for (std::size_t k = 0; k < recursion.size(); ++k) {
    const double y = cosim::value_at(closed, static_cast<int>(k));
    INFO("k = " << k);
    CHECK(std::abs(y - recursion[k]) <=
          kClosedFormVsRecursion * std::max(1.0, std::abs(recursion[k])));
  }
}

TransferFunction ramp_plant() {
  // 4 y(k+2) - 3 y(k) = u(k) (the seed's statement prints "- y(k)"; docs/seed-cases.md).
  return cosim::to_transfer_function(
      cosim::ForwardDifferenceEquation{vec({4.0, 0.0, -3.0}), vec({1.0})});
}

cosim::StateSpace seed_state_space() {
  return cosim::StateSpace{Eigen::Vector2d(0.5, 2.0).asDiagonal().toDenseMatrix(),
                           Eigen::Vector2d(2.0, 1.0), Eigen::RowVector2d(1.0, 2.0),
                           Eigen::MatrixXd::Zero(1, 1), 1.0};
}

}  // namespace

TEST_CASE("C1: ramp response of 4 y(k+2) - 3 y(k) = u(k) in closed form", "[lti][response]") {
  const ModalResponse y = cosim::forced_response(ramp_plant(), DiscreteInput::ramp());
  const auto& seed = discrete_seed()["C1_ramp"]["closed_form_coeffs"];
  const double a = std::sqrt(3.0) / 2.0;
  CHECK(std::abs(seed["pole"].get<double>() - a) < 1e-15);

  const cosim::Mode& plus = find_mode(y, a, 0);
  const cosim::Mode& minus = find_mode(y, -a, 0);
  CHECK(plus.origin == ModeOrigin::system);
  CHECK(std::abs(plus.coefficient - seed["c_plus"].get<double>()) <= kResidue * 8.0);
  CHECK(std::abs(minus.coefficient - seed["c_minus"].get<double>()) <= kResidue);
  // Worked here: residue of (1/4)/((z^2 - 3/4)(z - 1)^2) at a is 1/(8 a (a - 1)^2).
  CHECK(std::abs(plus.coefficient - 1.0 / (8.0 * a * (a - 1.0) * (a - 1.0))) <= kResidue * 8.0);
  // Particular part k - 8.
  CHECK(find_mode(y, 1.0, 0).origin == ModeOrigin::input);
  CHECK(std::abs(find_mode(y, 1.0, 0).coefficient + 8.0) <= kResidue * 8.0);
  CHECK(std::abs(find_mode(y, 1.0, 1).coefficient - 1.0) <= kResidue);

  // The seed prints 8.0386 and 0.9998 k (rounded through 0.866); the exact values are
  // 8.04145 and k, as its own reference computation says.
  CHECK(cosim::format_response(y) == "y(k) = 8.0415 * 0.8660^k - 0.0415 * (-0.8660)^k - 8 + 1 * k");
  REQUIRE_FALSE(y.no_split_reason);
  CHECK(cosim::format_response(cosim::transient_part(y)) ==
        "y(k) = 8.0415 * 0.8660^k - 0.0415 * (-0.8660)^k");
  CHECK(cosim::format_response(cosim::steady_state_part(y)) == "y(k) = -8 + 1 * k");

  const std::vector<double> recursion =
      cosim::forced_response_sequence(ramp_plant(), DiscreteInput::ramp(), kSamples);
  check_against_recursion(y, recursion);
  const auto& seed_y = discrete_seed()["C1_ramp"]["y_recursion_k0_10"];
  for (std::size_t k = 0; k < seed_y.size(); ++k) CHECK(recursion[k] == seed_y[k].get<double>());
  // The seed's printed formula misses the recursion by ~3e-3; the exact one does not.
  const double seed_formula_error =
      std::abs(discrete_seed()["C1_ramp"]["seed_formula_minus_recursion"][10].get<double>());
  CHECK(seed_formula_error > 1e-3);
}

TEST_CASE("C2: free response C A^k x0 of A = diag(0.5, 2)", "[lti][response]") {
  const cosim::StateSpace ss = seed_state_space();
  const Eigen::Vector2d x0(1.0, 2.0);
  const ModalResponse y = cosim::free_response(ss, x0);
  // y(k) = 0.5^k + 4 * 2^k.
  CHECK(std::abs(find_mode(y, 0.5, 0).coefficient - 1.0) <= kResidue);
  CHECK(std::abs(find_mode(y, 2.0, 0).coefficient - 4.0) <= kResidue);
  CHECK(cosim::format_response(y) == "y(k) = 4 * 2.0000^k + 1 * 0.5000^k");
  CHECK(y.no_split_reason.has_value());  // the mode 2^k never dies out

  const cosim::StateTrajectory run = cosim::simulate(ss, x0, std::vector<double>(kSamples, 0.0));
  check_against_recursion(y, run.outputs);
  const auto& seed_y = discrete_seed()["C2_state_space"]["y_free_k0_10"];
  for (std::size_t k = 0; k < seed_y.size(); ++k) {
    CHECK(run.outputs[k] == seed_y[k].get<double>());  // dyadic: exact
  }
  CHECK(run.states[3].isApprox(Eigen::Vector2d(0.125, 16.0)));
}

TEST_CASE("C2: forced response to (-1)^k has no transient/steady split", "[lti][response]") {
  const cosim::StateSpace ss = seed_state_space();
  // G(z) = (4z - 5)/(z^2 - 2.5 z + 1) (the seed's difference equation prints y(k-2) twice).
  const TransferFunction g = cosim::to_transfer_function(ss);
  CHECK(cosim::test::coefficient_error(g.num, vec({4.0, -5.0})) < 1e-14);
  CHECK(cosim::test::coefficient_error(g.den, vec({1.0, -2.5, 1.0})) < 1e-14);

  const ModalResponse y = cosim::forced_response(ss, DiscreteInput::alternating());
  // y(k) = -2 (-1)^k + (4/3) 0.5^k + (2/3) 2^k.
  CHECK(std::abs(find_mode(y, -1.0, 0).coefficient + 2.0) <= kResidue);
  CHECK(std::abs(find_mode(y, 0.5, 0).coefficient - 4.0 / 3.0) <= kResidue);
  CHECK(std::abs(find_mode(y, 2.0, 0).coefficient - 2.0 / 3.0) <= kResidue);
  CHECK(cosim::format_response(y) == "y(k) = 0.6667 * 2.0000^k + 1.3333 * 0.5000^k - 2 * (-1)^k");
  REQUIRE(y.no_split_reason.has_value());
  CHECK_THAT(*y.no_split_reason, Contains("2.0") && Contains("outside the unit circle"));
  CHECK_THROWS_WITH(cosim::transient_part(y), Contains("outside the unit circle"));
  CHECK_THROWS_WITH(cosim::steady_state_part(y), Contains("no transient/steady-state split"));

  const std::vector<double> u = cosim::input_sequence(DiscreteInput::alternating(), kSamples);
  const cosim::StateTrajectory run = cosim::simulate(ss, Eigen::Vector2d::Zero(), u);
  check_against_recursion(y, run.outputs);
  check_against_recursion(
      y, cosim::forced_response_sequence(g, DiscreteInput::alternating(), kSamples));
  const auto& seed_y = discrete_seed()["C2_state_space"]["y_forced_k0_10"];
  for (std::size_t k = 0; k < seed_y.size(); ++k) {
    CHECK(run.outputs[k] == seed_y[k].get<double>());  // dyadic: exact
  }
}

TEST_CASE("impulse and step responses of 1/(z - 0.5)", "[lti][response]") {
  const TransferFunction g = cosim::test::tf({1.0}, {1.0, -0.5}, 1.0);
  // Impulse: Y/z = 1/(z (z - 0.5)) = 2/(z - 0.5) - 2/z, y = 2 * 0.5^k - 2 delta(k).
  const ModalResponse impulse = cosim::forced_response(g, DiscreteInput::impulse());
  CHECK(cosim::format_response(impulse) == "y(k) = 2 * 0.5000^k - 2 * delta(k)");
  CHECK(cosim::format_response(cosim::steady_state_part(impulse)) == "y(k) = 0");
  check_against_recursion(impulse,
                          cosim::forced_response_sequence(g, DiscreteInput::impulse(), kSamples));
  // Step: y = 2 - 2 * 0.5^k (DC gain 2).
  const ModalResponse step = cosim::forced_response(g, DiscreteInput::step());
  CHECK(cosim::format_response(step) == "y(k) = -2 * 0.5000^k + 2");
  check_against_recursion(step,
                          cosim::forced_response_sequence(g, DiscreteInput::step(), kSamples));
}

TEST_CASE("a geometric input at a system pole resonates: k 0.5^k", "[lti][response]") {
  // Y = z/(z - 0.5)^2, y(k) = k 0.5^(k-1) = 2 k 0.5^k: system pole = input pole.
  const TransferFunction g = cosim::test::tf({1.0}, {1.0, -0.5}, 1.0);
  const ModalResponse y = cosim::forced_response(g, DiscreteInput::geometric(0.5));
  CHECK(cosim::format_response(y) == "y(k) = 2 * k * 0.5000^k");
  CHECK(find_mode(y, 0.5, 1).origin == ModeOrigin::system_and_input);
  REQUIRE(y.no_split_reason.has_value());
  CHECK_THAT(*y.no_split_reason, Contains("also a pole of the input"));
  check_against_recursion(
      y, cosim::forced_response_sequence(g, DiscreteInput::geometric(0.5), kSamples));
}

TEST_CASE("sine input: the steady state is |G| sin(w k + arg G)", "[lti][response]") {
  const TransferFunction g = cosim::test::tf({1.0}, {1.0, -0.5}, 1.0);
  const double w = std::numbers::pi / 4.0;
  const ModalResponse y = cosim::forced_response(g, DiscreteInput::sine(w));
  REQUIRE_FALSE(y.no_split_reason);
  check_against_recursion(y, cosim::forced_response_sequence(g, DiscreteInput::sine(w), kSamples));
  const std::complex<double> gain = cosim::evaluate(g, std::polar(1.0, w));
  const ModalResponse steady = cosim::steady_state_part(y);
  for (int k = 0; k < kSamples; ++k) {
    // Residue rounding only: 1e-12.
    CHECK(std::abs(cosim::value_at(steady, k) -
                   std::abs(gain) * std::sin(w * k + std::arg(gain))) <= kResidue);
  }
  CHECK_THAT(cosim::format_response(steady),
             Contains("cos(0.7854 k)") && Contains("sin(0.7854 k)"));
}

TEST_CASE("complex system poles print as a damped cosine and sine", "[lti][response]") {
  // G = 1/(z^2 - z + 0.5): poles 0.5 +- 0.5i = 0.7071 e^(+-i pi/4); DC gain 1/0.5 = 2.
  const TransferFunction g = cosim::test::tf({1.0}, {1.0, -1.0, 0.5}, 1.0);
  const ModalResponse y = cosim::forced_response(g, DiscreteInput::step());
  REQUIRE_FALSE(y.no_split_reason);
  check_against_recursion(y, cosim::forced_response_sequence(g, DiscreteInput::step(), kSamples));
  const std::string formula = cosim::format_response(y);
  CHECK_THAT(formula, Contains("0.7071^k * (") && Contains("cos(0.7854 k)"));
  CHECK_THAT(formula, Catch::EndsWith(" + 2"));
}

TEST_CASE("free response of a defective A has k lambda^k terms", "[lti][response]") {
  // A = [[0.5, 1], [0, 0.5]] (one Jordan block), C = [1, 0], x0 = [0, 1]:
  // y(k) = k 0.5^(k-1) = 2 k 0.5^k.
  cosim::StateSpace ss{(Eigen::Matrix2d() << 0.5, 1.0, 0.0, 0.5).finished(),
                       Eigen::Vector2d(0.0, 1.0), Eigen::RowVector2d(1.0, 0.0),
                       Eigen::MatrixXd::Zero(1, 1), 1.0};
  const Eigen::Vector2d x0(0.0, 1.0);
  const ModalResponse y = cosim::free_response(ss, x0);
  CHECK(cosim::format_response(y) == "y(k) = 2 * k * 0.5000^k");
  check_against_recursion(y, cosim::simulate(ss, x0, std::vector<double>(kSamples, 0.0)).outputs);
  // Nilpotent A = [[0, 1], [0, 0]]: y = delta(k - 1).
  ss.A << 0.0, 1.0, 0.0, 0.0;
  const ModalResponse nilpotent = cosim::free_response(ss, x0);
  CHECK(cosim::format_response(nilpotent) == "y(k) = 1 * delta(k - 1)");
  check_against_recursion(nilpotent,
                          cosim::simulate(ss, x0, std::vector<double>(kSamples, 0.0)).outputs);
}

TEST_CASE("discrete responses refuse what has no closed form in k", "[lti][response]") {
  CHECK_THROWS_WITH(
      cosim::forced_response(cosim::test::tf({1.0, 0.0}, {1.0}, 1.0), DiscreteInput::step()),
      Contains("improper"));
  CHECK_THROWS_WITH(
      cosim::forced_response(cosim::test::tf({1.0}, {1.0, 1.0}), DiscreteInput::step()),
      Contains("continuous"));
  const TransferFunction g = cosim::test::tf({1.0}, {1.0, -0.5}, 1.0);
  CHECK_THROWS_WITH(cosim::forced_response(g, DiscreteInput::geometric(0.0)), Contains("nonzero"));
  CHECK_THROWS_WITH(cosim::forced_response(g, DiscreteInput::sine(0.0)), Contains("(0, pi)"));
  CHECK_THROWS_WITH(cosim::free_response(seed_state_space(), Eigen::Vector3d::Zero()),
                    Contains("x0 has 3 entries"));
}
