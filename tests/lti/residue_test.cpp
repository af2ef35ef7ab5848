// Partial fractions against expansions worked by hand (simple, complex, double and triple
// poles, a direct term) and MATLAB's documented `residue` example.
#include "cosim/lti/residue.hpp"

#include <complex>

#include <catch2/catch.hpp>

#include "cosim/core/error.hpp"
#include "tests/lti/lti_test_support.hpp"

using cosim::PartialFractions;
using cosim::test::vec;
using Complex = std::complex<double>;

namespace {

// Simple poles come from companion eigenvalues (~1e-15 relative) and the residues from a
// few products: 1e-12 leaves a wide margin.
constexpr double kSimplePoles = 1e-12;
// A repeated pole is the mean of its spread copies (accurate to ~1e-14 for these exact
// coefficients, since the mean is fixed by the trace), the residues lose a little more in
// the power-series division.
constexpr double kRepeatedPoles = 1e-10;

bool near(Complex a, Complex b, double tol) { return std::abs(a - b) <= tol; }

}  // namespace

TEST_CASE("1/((z-a)(z-b)) has residues 1/(a-b) and -1/(a-b)", "[lti][residue]") {
  const double a = 0.5;
  const double b = 0.2;
  const PartialFractions f = cosim::residue(vec({1.0}), vec({1.0, -(a + b), a * b}));
  REQUIRE(f.terms.size() == 2);
  CHECK(f.direct.size() == 0);
  // Ordered by decreasing |p|: a first.
  CHECK(near(f.terms[0].pole, a, kSimplePoles));
  CHECK(near(f.terms[0].residues[0], 1.0 / (a - b), kSimplePoles));
  CHECK(near(f.terms[1].pole, b, kSimplePoles));
  CHECK(near(f.terms[1].residues[0], -1.0 / (a - b), kSimplePoles));
}

TEST_CASE("MATLAB's example (-4 s + 8)/(s^2 + 6 s + 8)", "[lti][residue]") {
  // MATLAB documents r = [-12; 8], p = [-4; -2], k = []; by hand (-4s+8)/(s+2) at -4 is
  // 24/(-2) = -12 and (-4s+8)/(s+4) at -2 is 16/2 = 8.
  const PartialFractions f = cosim::residue(vec({-4.0, 8.0}), vec({1.0, 6.0, 8.0}));
  REQUIRE(f.terms.size() == 2);
  CHECK(near(f.terms[0].pole, -4.0, kSimplePoles));
  CHECK(near(f.terms[0].residues[0], -12.0, kSimplePoles));
  CHECK(near(f.terms[1].pole, -2.0, kSimplePoles));
  CHECK(near(f.terms[1].residues[0], 8.0, kSimplePoles));
}

TEST_CASE("a double pole: 1/((z-1)^2 (z-0.5))", "[lti][residue]") {
  // r at 0.5: 1/(0.5-1)^2 = 4; at 1: r_2 = 1/(1-0.5) = 2, r_1 = d/dz 1/(z-0.5) at 1 = -4.
  const Eigen::VectorXd den = cosim::poly_multiply(vec({1.0, -2.0, 1.0}), vec({1.0, -0.5}));
  const PartialFractions f = cosim::residue(vec({1.0}), den);
  REQUIRE(f.terms.size() == 2);
  REQUIRE(f.terms[0].multiplicity() == 2);
  CHECK(near(f.terms[0].pole, 1.0, kRepeatedPoles));
  CHECK(near(f.terms[0].residues[0], -4.0, kRepeatedPoles));
  CHECK(near(f.terms[0].residues[1], 2.0, kRepeatedPoles));
  REQUIRE(f.terms[1].multiplicity() == 1);
  CHECK(near(f.terms[1].residues[0], 4.0, kRepeatedPoles));
}

TEST_CASE("a triple pole: x^2/(x+1)^3 = 1/(x+1) - 2/(x+1)^2 + 1/(x+1)^3", "[lti][residue]") {
  // x^2 = (x+1)^2 - 2 (x+1) + 1. The three computed roots are spread by ~1e-5 around -1.
  const PartialFractions f = cosim::residue(vec({1.0, 0.0, 0.0}), vec({1.0, 3.0, 3.0, 1.0}));
  REQUIRE(f.terms.size() == 1);
  REQUIRE(f.terms[0].multiplicity() == 3);
  CHECK(f.terms[0].pole.imag() == 0.0);
  CHECK(near(f.terms[0].pole, -1.0, kRepeatedPoles));
  CHECK(near(f.terms[0].residues[0], 1.0, kRepeatedPoles));
  CHECK(near(f.terms[0].residues[1], -2.0, kRepeatedPoles));
  CHECK(near(f.terms[0].residues[2], 1.0, kRepeatedPoles));
}

TEST_CASE("an improper function: direct term and complex residues", "[lti][residue]") {
  // (2 s^4 + s)/(s^2 + 1) = 2 s^2 - 2 + (s + 2)/(s^2 + 1); at s = i the residue is
  // (i + 2)/(2 i) = 0.5 - i, at -i its conjugate.
  const PartialFractions f = cosim::residue(vec({2.0, 0.0, 0.0, 1.0, 0.0}), vec({1.0, 0.0, 1.0}));
  REQUIRE(f.direct.size() == 3);
  CHECK((f.direct - vec({2.0, 0.0, -2.0})).cwiseAbs().maxCoeff() <= kSimplePoles);
  REQUIRE(f.terms.size() == 2);
  CHECK(near(f.terms[0].pole, Complex(0.0, 1.0), kSimplePoles));
  CHECK(near(f.terms[0].residues[0], Complex(0.5, -1.0), kSimplePoles));
  CHECK(near(f.terms[1].pole, Complex(0.0, -1.0), kSimplePoles));
  CHECK(near(f.terms[1].residues[0], Complex(0.5, 1.0), kSimplePoles));
}

TEST_CASE("residue_inverse rebuilds b and a", "[lti][residue]") {
  struct Case {
    Eigen::VectorXd b;
    Eigen::VectorXd a;
  };
  const std::vector<Case> cases = {
      {vec({-4.0, 8.0}), vec({1.0, 6.0, 8.0})},
      {vec({1.0, 2.0}), vec({1.0, -2.0, 1.0})},
      {vec({1.0, 0.0, 0.0}), vec({1.0, 3.0, 3.0, 1.0})},
      {vec({2.0, 0.0, 0.0, 1.0, 0.0}), vec({1.0, 0.0, 1.0})},
      {vec({3.0, -1.0, 2.0}), vec({2.0, -1.0, 0.5, 0.25})},
  };
  for (const Case& c : cases) {
    const PartialFractions f = cosim::residue(c.b, c.a);
    const cosim::RationalFunction back = cosim::residue_inverse(f);
    // Monic a: b scales by a's leading coefficient.
    CHECK(cosim::test::coefficient_error(back.den, c.a / c.a[0]) <= kRepeatedPoles);
    CHECK(cosim::test::coefficient_error(back.num, c.b / c.a[0]) <= kRepeatedPoles);
    // And the expansion is the function at a point away from the poles.
    const Complex x(0.3, 0.7);
    const Complex direct = cosim::poly_evaluate(c.b, x) / cosim::poly_evaluate(c.a, x);
    CHECK(std::abs(cosim::evaluate(f, x) - direct) <= kRepeatedPoles * std::abs(direct));
  }
}

TEST_CASE("residue refuses a zero denominator and unpaired complex residues", "[lti][residue]") {
  CHECK_THROWS_WITH(cosim::residue(vec({1.0}), vec({0.0})), Catch::Contains("zero polynomial"));
  PartialFractions f = cosim::residue(vec({1.0}), vec({1.0, 0.0, 1.0}));
  f.terms[0].residues[0] += Complex(1.0, 0.0);  // no longer the conjugate of the other
  CHECK_THROWS_WITH(cosim::residue_inverse(f), Catch::Contains("not conjugate"));
}
