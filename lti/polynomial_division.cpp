#include "cosim/lti/polynomial_division.hpp"

#include "cosim/core/error.hpp"

namespace cosim {

PolynomialDivision poly_divide(const Eigen::VectorXd& b, const Eigen::VectorXd& a) {
  if (a.size() == 0 || a[0] == 0.0) {
    throw InputError("polynomial division: the divisor needs a nonzero leading coefficient");
  }
  if (b.size() < a.size()) return PolynomialDivision{Eigen::VectorXd(0), b};
  Eigen::VectorXd remainder = b;
  Eigen::VectorXd quotient(b.size() - a.size() + 1);
  for (Eigen::Index i = 0; i < quotient.size(); ++i) {
    quotient[i] = remainder[i] / a[0];
    remainder.segment(i, a.size()) -= quotient[i] * a;
  }
  return PolynomialDivision{quotient, remainder.tail(a.size() - 1)};
}

}  // namespace cosim
