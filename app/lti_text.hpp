// Polynomials and complex numbers as `cosim analyze` and report.html show them: numbers
// with 6 significant digits (number_text), polynomials in descending powers, complex
// numbers as "re+imj".
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>

#include "cosim/lti/polynomial.hpp"

namespace cosim {

// "2 s^2 - 3 s + 1", zero terms skipped ("0" when every coefficient is 0).
std::string polynomial_text(const Eigen::VectorXd& coefficients, const std::string& variable);

// "-1, 0.5+0.2j, 0.5-0.2j"; "none" when empty.
std::string roots_text(const Roots& roots);

}  // namespace cosim
