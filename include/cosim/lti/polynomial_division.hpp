// Long division of real polynomials (descending coefficients): b = q a + r with
// deg r < deg a. Used where an exact factor is taken out (cancelled roots, direct terms).
#pragma once

#include <Eigen/Dense>

namespace cosim {

struct PolynomialDivision {
  Eigen::VectorXd quotient;   // size 0 when deg b < deg a
  Eigen::VectorXd remainder;  // a.size() - 1 coefficients (b itself when deg b < deg a)
};

// Throws InputError when a is empty or its leading coefficient is zero.
PolynomialDivision poly_divide(const Eigen::VectorXd& b, const Eigen::VectorXd& a);

}  // namespace cosim
