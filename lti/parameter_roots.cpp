#include "cosim/lti/parameter_roots.hpp"

#include "cosim/core/complex_text.hpp"
#include "cosim/core/parameter_matrix.hpp"
#include "cosim/lti/polynomial.hpp"

namespace cosim {

Roots conjugate_closed_roots(ParameterMap& p, std::string_view key) {
  const Roots roots = p.complex_numbers(key);
  p.require_within(key, Limit::model_order, static_cast<double>(roots.size()), "roots");
  if (const auto lone = pair_conjugates(roots).unpaired) {
    p.fail(key, complex_text(*lone) + " has no conjugate " + complex_text(std::conj(*lone)) +
                    " in the list: complex values come in conjugate pairs");
  }
  return roots;
}

TransferFunction parameter_transfer_function(ParameterMap& p, double period_s,
                                             const std::string& why_proper) {
  const Eigen::VectorXd num = parameter_coefficients(p, "num");
  const Eigen::VectorXd den = parameter_coefficients(p, "den");
  if (den.isZero(0.0)) p.fail("den", "is the zero polynomial");
  const Eigen::Index num_degree = poly_degree(num);
  const Eigen::Index den_degree = poly_degree(den);
  if (num_degree > den_degree) {
    p.fail("num", "improper: degree " + std::to_string(num_degree) + " above the denominator's " +
                      std::to_string(den_degree) + " (" + why_proper + ")");
  }
  return make_transfer_function(num, den, period_s);
}

ZeroPoleGain parameter_zero_pole_gain(ParameterMap& p, const std::string& why_proper) {
  const Roots zeros = p.has("zeros") ? conjugate_closed_roots(p, "zeros") : Roots{};
  p.allow("zeros");
  const Roots poles = conjugate_closed_roots(p, "poles");
  const double gain = p.number("gain");
  if (zeros.size() > poles.size()) {
    p.fail("zeros", "improper: " + std::to_string(zeros.size()) + " zeros and " +
                        std::to_string(poles.size()) + " poles (" + why_proper + ")");
  }
  return {zeros, poles, gain, 0.0};
}

}  // namespace cosim
