// Transfer functions against products, roots and gains worked by hand.
#include "cosim/lti/transfer_function.hpp"

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "cosim/core/error.hpp"
#include "tests/lti/lti_test_support.hpp"

using cosim::make_transfer_function;
using cosim::TransferFunction;
using cosim::test::tf;
using cosim::test::vec;

namespace {

// Coefficient-wise agreement; products of short exact decimals are exact to a few ulps.
constexpr double kExactArithmetic = 1e-13;

bool same(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double tol = kExactArithmetic) {
  return a.size() == b.size() && (a - b).cwiseAbs().maxCoeff() <= tol;
}

}  // namespace

TEST_CASE("make_transfer_function normalizes to a monic denominator", "[lti][tf]") {
  // (0 s^2 + 2 s + 4) / (2 s^2 + 6 s + 4) = (s + 2) / (s^2 + 3 s + 2).
  const TransferFunction h = tf({0.0, 2.0, 4.0}, {2.0, 6.0, 4.0});
  CHECK(same(h.num, vec({1.0, 2.0})));
  CHECK(same(h.den, vec({1.0, 3.0, 2.0})));
  CHECK_THROWS_WITH(tf({1.0}, {0.0, 0.0}), Catch::Contains("denominator is the zero polynomial"));
  CHECK_THROWS_WITH(tf({1.0}, {1.0, 1.0}, -0.1), Catch::Contains("period must be 0"));
}

TEST_CASE("zeros/poles/gain round trip", "[lti][tf]") {
  // H = 3 (s + 1) / ((s + 2)(s^2 + 2 s + 5)) = (3 s + 3) / (s^3 + 4 s^2 + 9 s + 10).
  const TransferFunction h = tf({3.0, 3.0}, {1.0, 4.0, 9.0, 10.0});
  const cosim::ZeroPoleGain zpk = cosim::to_zero_pole_gain(h);
  REQUIRE(zpk.zeros.size() == 1);
  CHECK(std::abs(zpk.zeros[0] + 1.0) < 1e-12);
  CHECK(zpk.gain == 3.0);
  REQUIRE(zpk.poles.size() == 3);
  double max_pole_error = 0.0;
  for (const auto p : zpk.poles) {
    // Each pole must be one of -2, -1 +- 2i (companion eigenvalues: ~1e-15 relative).
    const double d = std::min({std::abs(p + 2.0), std::abs(p - std::complex<double>(-1.0, 2.0)),
                               std::abs(p - std::complex<double>(-1.0, -2.0))});
    max_pole_error = std::max(max_pole_error, d);
  }
  CHECK(max_pole_error < 1e-12);
  const TransferFunction back = cosim::to_transfer_function(zpk);
  CHECK(same(back.num, h.num, 1e-12));
  CHECK(same(back.den, h.den, 1e-12));
}

TEST_CASE("series and negative feedback connections", "[lti][tf]") {
  const TransferFunction g = tf({1.0}, {1.0, 1.0});  // 1/(s+1)
  // 1/(s+1) in unity negative feedback: 1/(s+2).
  const TransferFunction cl = cosim::unity_feedback(g);
  CHECK(same(cl.num, vec({1.0})));
  CHECK(same(cl.den, vec({1.0, 2.0})));
  // K/s with H = 1/(s+a), K = 4, a = 3: K (s+a) / (s (s+a) + K) = (4 s + 12)/(s^2 + 3 s + 4).
  const TransferFunction fb = cosim::feedback(tf({4.0}, {1.0, 0.0}), tf({1.0}, {1.0, 3.0}));
  CHECK(same(fb.num, vec({4.0, 12.0})));
  CHECK(same(fb.den, vec({1.0, 3.0, 4.0})));
  // (s+2)/(s+1) * 1/(s+3) = (s+2)/(s^2+4s+3).
  const TransferFunction s = cosim::series(tf({1.0, 2.0}, {1.0, 1.0}), tf({1.0}, {1.0, 3.0}));
  CHECK(same(s.num, vec({1.0, 2.0})));
  CHECK(same(s.den, vec({1.0, 4.0, 3.0})));
  CHECK_THROWS_WITH(cosim::series(g, tf({1.0}, {1.0, 0.5}, 0.1)),
                    Catch::Contains("different periods"));
}

TEST_CASE("dc_gain at s = 0 and z = 1, with poles there", "[lti][tf]") {
  // 3 (s+1)/((s+2)(s^2+2s+5)) at s = 0: 3/(2*5) = 0.3.
  CHECK(cosim::dc_gain(tf({3.0, 3.0}, {1.0, 4.0, 9.0, 10.0})) == Approx(0.3).epsilon(1e-15));
  // 0.5/(z - 0.5) at z = 1: 1.
  CHECK(cosim::dc_gain(tf({0.5}, {1.0, -0.5}, 0.1)) == Approx(1.0).epsilon(1e-15));
  // Integrators: 2/(s (s+1)) and -0.1/(z - 1) have infinite gain, signed like num.
  CHECK(cosim::dc_gain(tf({2.0}, {1.0, 1.0, 0.0})) == std::numeric_limits<double>::infinity());
  CHECK(cosim::dc_gain(tf({-0.1}, {1.0, -1.0}, 0.1)) == -std::numeric_limits<double>::infinity());
  CHECK_THROWS_WITH(cosim::dc_gain(tf({1.0, 0.0}, {1.0, 1.0, 0.0})), Catch::Contains("0/0"));
}

TEST_CASE("evaluate at a complex point", "[lti][tf]") {
  // 1/(s+1) at s = i: 1/(1+i) = (1-i)/2.
  const auto value = cosim::evaluate(tf({1.0}, {1.0, 1.0}), {0.0, 1.0});
  CHECK(std::abs(value - std::complex<double>(0.5, -0.5)) < 1e-15);
}
