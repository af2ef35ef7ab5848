// Root locus against loops whose closed-loop poles are known in closed form.
#include "cosim/lti/root_locus.hpp"

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "cosim/core/error.hpp"
#include "tests/lti/lti_test_support.hpp"

using cosim::Roots;
using cosim::test::tf;

namespace {

// Companion-matrix eigenvalues of short polynomials with O(1) coefficients: a few ulps,
// except at a double root, where they split by sqrt(eps).
constexpr double kRoot = 1e-12;

// Sorted by real part, then imaginary part, to compare with a closed form.
Roots sorted(Roots r) {
  std::sort(r.begin(), r.end(), [](const auto& a, const auto& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return r;
}

}  // namespace

TEST_CASE("root locus of 1/(s(s+2)): s^2 + 2 s + k = 0", "[lti][root_locus]") {
  // Real roots -1 +- sqrt(1 - k) below the breakaway k = 1, then -1 +- j sqrt(k - 1).
  const std::vector<double> gains{0.001, 0.19, 0.75, 2.0, 10.0, 1000.0};
  const std::vector<Roots> locus = cosim::root_locus(tf({1.0}, {1.0, 2.0, 0.0}), gains);
  REQUIRE(locus.size() == gains.size());
  for (std::size_t i = 0; i < gains.size(); ++i) {
    const double k = gains[i];
    INFO("k = " << k);
    const Roots r = sorted(locus[i]);
    REQUIRE(r.size() == 2);
    if (k < 1.0) {
      CHECK(r[0].real() == Approx(-1.0 - std::sqrt(1.0 - k)).epsilon(kRoot));
      CHECK(r[1].real() == Approx(-1.0 + std::sqrt(1.0 - k)).epsilon(kRoot));
      CHECK(std::abs(r[0].imag()) + std::abs(r[1].imag()) == 0.0);
    } else {
      CHECK(r[0].real() == Approx(-1.0).epsilon(kRoot));
      CHECK(r[1].real() == Approx(-1.0).epsilon(kRoot));
      CHECK(r[0].imag() == Approx(-std::sqrt(k - 1.0)).epsilon(kRoot));
      CHECK(r[1].imag() == Approx(std::sqrt(k - 1.0)).epsilon(kRoot));
    }
  }
}

TEST_CASE("root locus of (s+3)/(s(s+1)): the complex branch is the circle |s + 3| = sqrt(6)",
          "[lti][root_locus]") {
  // s^2 + (1 + k) s + 3 k = 0 has complex roots for 5 - 2 sqrt(6) < k < 5 + 2 sqrt(6);
  // there |s + 3|^2 = 9 - 3 (1 + k) + 3 k = 6 and Re s = -(1 + k)/2.
  const std::vector<double> gains{0.2, 0.5, 1.0, 3.0, 5.0, 9.0};
  const std::vector<Roots> locus = cosim::root_locus(tf({1.0, 3.0}, {1.0, 1.0, 0.0}), gains);
  for (std::size_t i = 0; i < gains.size(); ++i) {
    INFO("k = " << gains[i]);
    REQUIRE(locus[i].size() == 2);
    for (const auto& s : locus[i]) {
      CHECK(std::abs(s.imag()) > 0.0);
      CHECK(std::abs(s + 3.0) == Approx(std::sqrt(6.0)).epsilon(kRoot));
      CHECK(s.real() == Approx(-(1.0 + gains[i]) / 2.0).epsilon(kRoot));
    }
  }
}

TEST_CASE("root locus of a discrete first-order loop 0.5/(z - 0.9): z = 0.9 - 0.5 k",
          "[lti][root_locus]") {
  const std::vector<double> gains{0.01, 1.0, 3.8, 4.0};
  const std::vector<Roots> locus = cosim::root_locus(tf({0.5}, {1.0, -0.9}, 0.1), gains);
  for (std::size_t i = 0; i < gains.size(); ++i) {
    REQUIRE(locus[i].size() == 1);
    CHECK(locus[i][0].real() == Approx(0.9 - 0.5 * gains[i]).epsilon(kRoot));
    CHECK(locus[i][0].imag() == 0.0);
  }
  // The locus leaves the unit circle at k = 3.8 (z = -1).
  CHECK(std::abs(locus[2][0]) == Approx(1.0).epsilon(kRoot));
}

TEST_CASE("root locus refuses an improper loop and a gain that is not positive",
          "[lti][root_locus]") {
  const std::vector<double> one{1.0};
  CHECK_THROWS_AS(cosim::root_locus(tf({1.0, 0.0, 1.0}, {1.0, 1.0}), one), cosim::InputError);
  const std::vector<double> zero{0.0};
  CHECK_THROWS_AS(cosim::root_locus(tf({1.0}, {1.0, 1.0}), zero), cosim::InputError);
}
