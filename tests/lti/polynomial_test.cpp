// Polynomial helpers against products and roots worked by hand.
#include "cosim/lti/polynomial.hpp"

#include <algorithm>

#include <catch2/catch.hpp>

#include "cosim/core/error.hpp"

using cosim::Roots;

namespace {

// Roots in a fixed order (by real, then imaginary part) so tests can compare them one by one.
Roots sorted(Roots r) {
  std::sort(r.begin(), r.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return r;
}

}  // namespace

TEST_CASE("poly_multiply and poly_add follow the coefficient algebra", "[lti][polynomial]") {
  // (x + 1)(x - 2) = x^2 - x - 2, exact in floating point.
  const Eigen::VectorXd product =
      cosim::poly_multiply(Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(1.0, -2.0));
  CHECK(product == Eigen::Vector3d(1.0, -1.0, -2.0));
  // (x^2 - x - 2) + (-x^2 + 3) = -x + 1: the leading x^2 cancels and is trimmed.
  CHECK(cosim::poly_add(product, Eigen::Vector3d(-1.0, 0.0, 3.0)) == Eigen::Vector2d(-1.0, 1.0));
}

TEST_CASE("poly_trim removes exact leading zeros only", "[lti][polynomial]") {
  CHECK(cosim::poly_trim(Eigen::Vector3d(0.0, 0.0, 5.0)) == Eigen::VectorXd::Constant(1, 5.0));
  CHECK(cosim::poly_trim(Eigen::Vector3d(0.0, 0.0, 0.0)) == Eigen::VectorXd::Zero(1));
  CHECK(cosim::poly_trim(Eigen::Vector2d(1e-300, 1.0)).size() == 2);
  // Relative trimming: 1e-17 against a scale of 1 is noise, 1e-3 is not.
  CHECK(cosim::poly_trim_relative(Eigen::Vector3d(1e-17, 1e-3, 1.0), Eigen::Vector3d::Ones(), 1e-10)
            .size() == 2);
}

TEST_CASE("poly_evaluate at a complex point", "[lti][polynomial]") {
  // x^2 + 1 at x = i is 0; at x = 1 + i it is (1+i)^2 + 1 = 1 + 2i.
  const Eigen::Vector3d p(1.0, 0.0, 1.0);
  CHECK(std::abs(cosim::poly_evaluate(p, {0.0, 1.0})) == 0.0);
  CHECK(cosim::poly_evaluate(p, {1.0, 1.0}) == std::complex<double>(1.0, 2.0));
}

TEST_CASE("poly_roots finds real, complex and zero roots", "[lti][polynomial]") {
  // x (x + 3)(x^2 + 2x + 5): roots 0, -3, -1 +- 2i. Companion eigenvalues are accurate to a
  // few eps times the root size; 1e-12 leaves room for that.
  const Eigen::VectorXd p = cosim::poly_multiply(
      cosim::poly_multiply(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 3.0)),
      Eigen::Vector3d(1.0, 2.0, 5.0));
  const Roots r = sorted(cosim::poly_roots(p));
  REQUIRE(r.size() == 4);
  CHECK(std::abs(r[0] - std::complex<double>(-3.0, 0.0)) < 1e-12);
  CHECK(std::abs(r[1] - std::complex<double>(-1.0, -2.0)) < 1e-12);
  CHECK(std::abs(r[2] - std::complex<double>(-1.0, 2.0)) < 1e-12);
  CHECK(r[3] == std::complex<double>(0.0, 0.0));
  CHECK(cosim::poly_roots(Eigen::VectorXd::Constant(1, 2.0)).empty());
  CHECK_THROWS_AS(cosim::poly_roots(Eigen::VectorXd::Zero(2)), cosim::InputError);
}

TEST_CASE("poly_roots keeps precision for widely scaled coefficients", "[lti][polynomial]") {
  // s^2 + 1535.714 s + 1.25e6 (the seed DC motor): roots -767.857 +- 812.647i by the
  // quadratic formula; 1e-10 relative is what the variable scaling must preserve.
  const double b = 1535.714285714286;
  const double c = 1250000.0000000002;
  const std::complex<double> expected(-b / 2.0, std::sqrt(c - b * b / 4.0));
  const Roots r = sorted(cosim::poly_roots(Eigen::Vector3d(1.0, b, c)));
  CHECK(std::abs(r[1] - expected) < 1e-10 * std::abs(expected));
}

TEST_CASE("poly_from_roots gives real coefficients for conjugate sets", "[lti][polynomial]") {
  // (x - 2)(x^2 + 2x + 5) = x^3 + 2x^2 + 5x - 2x^2 - 4x - 10 = x^3 + x - 10.
  const Eigen::VectorXd p = cosim::poly_from_roots({{-1.0, 2.0}, 2.0, {-1.0, -2.0}});
  REQUIRE(p.size() == 4);
  CHECK((p - Eigen::Vector4d(1.0, 0.0, 1.0, -10.0)).cwiseAbs().maxCoeff() < 1e-14);
  CHECK(cosim::is_conjugate_closed({{-1.0, 2.0}, {-1.0, -2.0}}));
  CHECK_FALSE(cosim::is_conjugate_closed({{-1.0, 2.0}, {-1.0, 2.0}}));
  CHECK_THROWS_WITH(cosim::poly_from_roots({{-1.0, 2.0}}),
                    Catch::Contains("no complex-conjugate partner"));
}
