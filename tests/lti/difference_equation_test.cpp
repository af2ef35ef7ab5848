// Difference equations against transfer functions worked by hand and the seed's recursion
// (docs/seed-cases.md case 2).
#include "cosim/lti/difference_equation.hpp"

#include <catch2/catch.hpp>

#include "cosim/core/error.hpp"
#include "tests/lti/lti_test_support.hpp"
#include "tests/seed_references.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

// Coefficients here are short decimals divided by a leading coefficient: exact to a few ulps.
constexpr double kExactArithmetic = 1e-14;

bool same(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && (a - b).cwiseAbs().maxCoeff() <= kExactArithmetic;
}

}  // namespace

TEST_CASE("forward form 4 y(k+2) - 3 y(k) = u(k) is W = 1/(4 z^2 - 3)", "[lti][difference]") {
  // The seed prints "- y(k)"; its solution and poles +-sqrt(3)/2 use -3 (docs/seed-cases.md).
  const TransferFunction w =
      cosim::to_transfer_function(ForwardDifferenceEquation{vec({4.0, 0.0, -3.0}), vec({1.0})});
  CHECK(same(w.num, vec({0.25})));
  CHECK(same(w.den, vec({1.0, 0.0, -0.75})));
  CHECK(w.period_s == 1.0);  // no period given: time in samples

  const DelayDifferenceEquation delay = cosim::to_delay_difference_equation(w);
  CHECK(same(delay.y_coefficients, vec({1.0, 0.0, -0.75})));
  CHECK(same(delay.u_coefficients, vec({0.0, 0.0, 0.25})));

  const ForwardDifferenceEquation forward = cosim::to_forward_difference_equation(w);
  CHECK(same(forward.y_coefficients, vec({1.0, 0.0, -0.75})));
  CHECK(same(forward.u_coefficients, vec({0.25})));
}

TEST_CASE("the recursion from rest reproduces the seed's ramp response", "[lti][difference]") {
  const DelayDifferenceEquation equation{vec({1.0, 0.0, -0.75}), vec({0.0, 0.0, 0.25})};
  std::vector<double> ramp;
  for (int k = 0; k <= 10; ++k) ramp.push_back(k);
  const std::vector<double> y = cosim::simulate_from_rest(equation, ramp);
  const auto& expected = cosim::test::seed_references()["discrete"]["C1_ramp"]["y_recursion_k0_10"];
  REQUIRE(y.size() == expected.size());
  for (std::size_t k = 0; k < y.size(); ++k) {
    // Dyadic values (0.25, 0.9375, ...): the recursion is exact in binary.
    CHECK(y[k] == expected[k].get<double>());
  }
}

TEST_CASE("delay forms of the seed's plants and their transfer functions", "[lti][difference]") {
  // y(k) - 2.5 y(k-1) + y(k-2) = 4 u(k-1) - 5 u(k-2) (the seed prints y(k-2) twice; the
  // second is u(k-2), as G(z) = (4z - 5)/(z^2 - 2.5 z + 1) shows).
  const TransferFunction g = cosim::to_transfer_function(
      DelayDifferenceEquation{vec({1.0, -2.5, 1.0}), vec({0.0, 4.0, -5.0})}, 0.1);
  CHECK(same(g.num, vec({4.0, -5.0})));
  CHECK(same(g.den, vec({1.0, -2.5, 1.0})));
  CHECK(g.period_s == 0.1);

  // y(k) - y(k-1) + 0.09 y(k-2) = u(k-2): two samples of delay.
  const TransferFunction p2 = cosim::to_transfer_function(
      DelayDifferenceEquation{vec({1.0, -1.0, 0.09}), vec({0.0, 0.0, 1.0})});
  CHECK(same(p2.num, vec({1.0})));
  CHECK(same(p2.den, vec({1.0, -1.0, 0.09})));

  // y(k) - 0.9 y(k-1) = u(k-1): P(z) = 1/(z - 0.9).
  const TransferFunction p1 =
      cosim::to_transfer_function(DelayDifferenceEquation{vec({1.0, -0.9}), vec({0.0, 1.0})});
  CHECK(same(p1.num, vec({1.0})));
  CHECK(same(p1.den, vec({1.0, -0.9})));

  // A pure delay y(k) = 2 u(k-2) has den z^2; absent trailing terms add no common z.
  const TransferFunction delay = cosim::to_transfer_function(
      DelayDifferenceEquation{vec({1.0, 0.0}), vec({0.0, 0.0, 2.0, 0.0})});
  CHECK(same(delay.num, vec({2.0})));
  CHECK(same(delay.den, vec({1.0, 0.0, 0.0})));
  const DelayDifferenceEquation back = cosim::to_delay_difference_equation(delay);
  CHECK(same(back.y_coefficients, vec({1.0})));
  CHECK(same(back.u_coefficients, vec({0.0, 0.0, 2.0})));
}

TEST_CASE("delay form round trip with direct feedthrough", "[lti][difference]") {
  // G = (2 z + 1) / (z - 0.5): y(k) - 0.5 y(k-1) = 2 u(k) + u(k-1).
  const TransferFunction g = cosim::test::tf({2.0, 1.0}, {1.0, -0.5}, 1.0);
  const DelayDifferenceEquation equation = cosim::to_delay_difference_equation(g);
  CHECK(same(equation.y_coefficients, vec({1.0, -0.5})));
  CHECK(same(equation.u_coefficients, vec({2.0, 1.0})));
  const TransferFunction back = cosim::to_transfer_function(equation);
  CHECK(same(back.num, g.num));
  CHECK(same(back.den, g.den));
}

TEST_CASE("difference equations that do not define a causal system are refused",
          "[lti][difference]") {
  using Catch::Contains;
  CHECK_THROWS_WITH(
      cosim::to_transfer_function(ForwardDifferenceEquation{vec({1.0, 0.5}), vec({1.0, 0.0, 0.0})}),
      Contains("not causal") && Contains("u(k+2)"));
  CHECK_THROWS_WITH(
      cosim::to_transfer_function(ForwardDifferenceEquation{vec({0.0, 1.0, 0.5}), vec({1.0})}),
      Contains("leading y coefficient a_n is zero"));
  CHECK_THROWS_WITH(
      cosim::to_transfer_function(ForwardDifferenceEquation{Eigen::VectorXd(0), vec({1.0})}),
      Contains("must not be empty"));
  CHECK_THROWS_WITH(
      cosim::to_transfer_function(DelayDifferenceEquation{vec({0.0, 1.0}), vec({1.0})}),
      Contains("coefficient of y(k) is zero"));
  CHECK_THROWS_WITH(
      cosim::to_transfer_function(DelayDifferenceEquation{vec({1.0}), vec({1.0})}, 0.0),
      Contains("period must be positive"));
  CHECK_THROWS_WITH(cosim::to_delay_difference_equation(cosim::test::tf({1.0, 0.0}, {1.0}, 1.0)),
                    Contains("improper"));
  CHECK_THROWS_WITH(cosim::to_forward_difference_equation(cosim::test::tf({1.0}, {1.0, 1.0})),
                    Contains("continuous"));
}
