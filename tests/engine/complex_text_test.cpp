// Complex numbers as scenario text.
#include "cosim/core/complex_text.hpp"

#include <catch2/catch.hpp>

using namespace cosim;

TEST_CASE("complex numbers parse in the forms engineers write them", "[complex_text]") {
  using C = std::complex<double>;
  CHECK(parse_complex("0.8") == C(0.8, 0.0));
  CHECK(parse_complex("-0.35") == C(-0.35, 0.0));
  CHECK(parse_complex("0.8+0.2j") == C(0.8, 0.2));
  CHECK(parse_complex("0.8 - 0.2j") == C(0.8, -0.2));
  CHECK(parse_complex("-2-3i") == C(-2.0, -3.0));
  CHECK(parse_complex("-3j") == C(0.0, -3.0));
  CHECK(parse_complex("j") == C(0.0, 1.0));
  CHECK(parse_complex("1-j") == C(1.0, -1.0));
  CHECK(parse_complex("2e-3+1.5e+2j") == C(2e-3, 150.0));
  CHECK(parse_complex("-1e-2-4E-1j") == C(-1e-2, -0.4));
}

TEST_CASE("text that is not one complex number is refused", "[complex_text]") {
  for (const char* bad :
       {"", "j2", "0.8+", "0.8+0.2", "1+2j+3j", "abc", "0.8++0.2j", "1e999", "0.8+0.2k", "++1"}) {
    INFO(bad);
    CHECK_FALSE(parse_complex(bad).has_value());
  }
}

TEST_CASE("complex numbers print as the shortest text that reads back", "[complex_text]") {
  using C = std::complex<double>;
  CHECK(complex_text(C(0.5, 0.0)) == "0.5");
  CHECK(complex_text(C(-1.0, 2.0)) == "-1+2j");
  CHECK(complex_text(C(-1.0, -2.0)) == "-1-2j");
  CHECK(complex_text(C(0.0, -3.0)) == "-3j");
  for (const C value : {C(0.1, 0.2), C(-767.857142857143, 812.4), C(1e-300, -1e300)}) {
    CHECK(parse_complex(complex_text(value)) == value);
  }
}
