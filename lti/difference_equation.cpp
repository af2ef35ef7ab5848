#include "cosim/lti/difference_equation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cosim/core/error.hpp"

namespace cosim {
namespace {

constexpr const char* kForwardLeadingZero =
    "the leading y coefficient a_n is zero, so the equation does not have order n; drop the "
    "leading zero";
constexpr const char* kDelayLeadingZero =
    "the coefficient of y(k) is zero, so the equation does not determine y(k)";

// Non-empty finite lists and a nonzero leading y coefficient (it fixes the order).
void require_coefficients(const Eigen::VectorXd& y, const Eigen::VectorXd& u, const char* form,
                          const char* leading_zero_reason) {
  const std::string what = std::string(form) + " difference equation: ";
  if (y.size() == 0 || u.size() == 0) {
    throw InputError(what + "the y and u coefficient lists must not be empty");
  }
  if (!y.allFinite() || !u.allFinite()) {
    throw InputError(what + "coefficients must be finite numbers");
  }
  if (y[0] == 0.0) throw InputError(what + leading_zero_reason);
}

void require_positive_period(double period_s) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw InputError("difference equation: the period must be positive (1 for time in samples)");
  }
}

// Trailing zeros of a delay-form list are terms that are absent (0 * y(k-n)); dropping them
// keeps z^max(n, m) from adding a common factor z to numerator and denominator.
Eigen::VectorXd drop_trailing_zeros(const Eigen::VectorXd& v) {
  Eigen::Index size = v.size();
  while (size > 1 && v[size - 1] == 0.0) --size;
  return v.head(size);
}

Eigen::VectorXd pad_right(const Eigen::VectorXd& v, Eigen::Index size) {
  Eigen::VectorXd padded = Eigen::VectorXd::Zero(size);
  padded.head(v.size()) = v;
  return padded;
}

TransferFunction require_discrete_proper(const TransferFunction& tf, const char* target) {
  const TransferFunction h = make_transfer_function(tf.num, tf.den, tf.period_s);
  if (!h.is_discrete()) {
    throw InputError(std::string("transfer function to ") + target +
                     ": the transfer function is continuous (period 0); a difference equation "
                     "needs a discrete one");
  }
  if (h.num.size() > h.den.size()) {
    throw InputError(std::string("transfer function to ") + target +
                     ": improper transfer function (numerator degree " +
                     std::to_string(h.num.size() - 1) + " > denominator degree " +
                     std::to_string(h.den.size() - 1) + "): y(k) would depend on future inputs");
  }
  return h;
}

}  // namespace

TransferFunction to_transfer_function(const ForwardDifferenceEquation& equation, double period_s) {
  require_coefficients(equation.y_coefficients, equation.u_coefficients, "forward-form",
                       kForwardLeadingZero);
  require_positive_period(period_s);
  const Eigen::Index n = equation.y_coefficients.size() - 1;
  const Eigen::Index m = poly_trim(equation.u_coefficients).size() - 1;
  if (m > n) {
    throw InputError("forward-form difference equation is not causal: u(k+" + std::to_string(m) +
                     ") appears with the highest output y(k+" + std::to_string(n) +
                     "), so the output would depend on a future input (need m <= n)");
  }
  return make_transfer_function(equation.u_coefficients, equation.y_coefficients, period_s);
}

TransferFunction to_transfer_function(const DelayDifferenceEquation& equation, double period_s) {
  require_coefficients(equation.y_coefficients, equation.u_coefficients, "delay-form",
                       kDelayLeadingZero);
  require_positive_period(period_s);
  const Eigen::VectorXd y = drop_trailing_zeros(equation.y_coefficients);
  const Eigen::VectorXd u = drop_trailing_zeros(equation.u_coefficients);
  // Multiplying by z^N, N = max(n, m), turns the powers of z^-1 into descending powers of z.
  const Eigen::Index size = std::max(y.size(), u.size());
  return make_transfer_function(pad_right(u, size), pad_right(y, size), period_s);
}

ForwardDifferenceEquation to_forward_difference_equation(const TransferFunction& tf) {
  const TransferFunction h = require_discrete_proper(tf, "forward-form difference equation");
  return ForwardDifferenceEquation{h.den, h.num};
}

DelayDifferenceEquation to_delay_difference_equation(const TransferFunction& tf) {
  const TransferFunction h = require_discrete_proper(tf, "delay-form difference equation");
  // Dividing by z^n: den becomes [1, a_1, ..., a_n]; num of degree m gets n - m leading
  // zeros (the input delay).
  Eigen::VectorXd u = Eigen::VectorXd::Zero(h.den.size());
  u.tail(h.num.size()) = h.num;
  return DelayDifferenceEquation{drop_trailing_zeros(h.den), drop_trailing_zeros(u)};
}

std::vector<double> simulate_from_rest(const DelayDifferenceEquation& equation,
                                       const std::vector<double>& u) {
  require_coefficients(equation.y_coefficients, equation.u_coefficients, "delay-form",
                       kDelayLeadingZero);
  const Eigen::VectorXd& a = equation.y_coefficients;
  const Eigen::VectorXd& b = equation.u_coefficients;
  std::vector<double> y(u.size(), 0.0);
  for (std::size_t k = 0; k < u.size(); ++k) {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < b.size() && static_cast<std::size_t>(i) <= k; ++i) {
      sum += b[i] * u[k - static_cast<std::size_t>(i)];
    }
    for (Eigen::Index i = 1; i < a.size() && static_cast<std::size_t>(i) <= k; ++i) {
      sum -= a[i] * y[k - static_cast<std::size_t>(i)];
    }
    y[k] = sum / a[0];
  }
  return y;
}

}  // namespace cosim
