// c2d and d2c of transfer functions: the substitution methods act on the polynomials
// directly (the coefficients come out as the hand formulas give them), matched acts on the
// zeros and poles, the hold-based methods go through the controllable canonical form.
#include <cmath>
#include <limits>
#include <string>

#include "cosim/core/error.hpp"
#include "cosim/lti/discretize.hpp"
#include "cosim/lti/discretize_request.hpp"

namespace cosim {
namespace {

Eigen::VectorXd poly_power(const Eigen::VectorXd& p, Eigen::Index exponent) {
  Eigen::VectorXd result = Eigen::VectorXd::Ones(1);
  for (Eigen::Index i = 0; i < exponent; ++i) result = poly_multiply(result, p);
  return result;
}

// N(x) of degree m, written over the common degree n as p2^n N(p1/p2) =
// sum_k N[k] p1^(m-k) p2^(n-m+k): the numerator of N after substituting x = p1(y)/p2(y).
Eigen::VectorXd substituted(const Eigen::VectorXd& N, Eigen::Index n, const Eigen::VectorXd& p1,
                            const Eigen::VectorXd& p2) {
  const Eigen::Index m = N.size() - 1;
  Eigen::VectorXd result = Eigen::VectorXd::Zero(1);
  for (Eigen::Index k = 0; k <= m; ++k) {
    result =
        poly_add(result, N[k] * poly_multiply(poly_power(p1, m - k), poly_power(p2, n - m + k)));
  }
  return result;
}

// H(x) with x = p1(y)/p2(y); the result has period period_s.
TransferFunction substitute(const TransferFunction& tf, const Eigen::VectorXd& p1,
                            const Eigen::VectorXd& p2, double period_s) {
  const TransferFunction h = make_transfer_function(tf.num, tf.den, tf.period_s);
  const Eigen::Index n = std::max(h.num.size(), h.den.size()) - 1;
  return make_transfer_function(substituted(h.num, n, p1, p2), substituted(h.den, n, p1, p2),
                                period_s);
}

// Octave control's matched pole-zero (inst/@tf/__c2d__.m), see discretize.hpp.
TransferFunction matched(const TransferFunction& tf, double T) {
  const ZeroPoleGain c = to_zero_pole_gain(tf);
  ZeroPoleGain d{{}, {}, 1.0, T};
  for (const auto z : c.zeros) d.zeros.push_back(std::exp(z * T));
  for (const auto p : c.poles) d.poles.push_back(std::exp(p * T));
  const auto zeros_at_infinity =
      static_cast<std::ptrdiff_t>(c.poles.size()) - static_cast<std::ptrdiff_t>(c.zeros.size());
  for (std::ptrdiff_t i = 0; i + 1 < zeros_at_infinity; ++i) d.zeros.push_back(-1.0);

  // Match the gain at real s = w_c, z = exp(w_c T): s = 0 unless a pole or zero is within
  // sqrt(eps) there, then step by 0.1/T (Octave's rule).
  const double tol = std::sqrt(std::numeric_limits<double>::epsilon());
  const auto root_near = [&](double w) {
    for (const auto& roots : {c.zeros, c.poles}) {
      for (const auto r : roots) {
        if (std::abs(r - w) < tol) return true;
      }
    }
    return false;
  };
  double w_c = 0.0;
  while (root_near(w_c)) w_c += 0.1 / T;
  const double w_d = std::exp(w_c * T);
  std::complex<double> gain = c.gain;
  for (const auto z : c.zeros) gain *= (w_c - z);
  for (const auto p : c.poles) gain /= (w_c - p);
  for (const auto p : d.poles) gain *= (w_d - p);
  for (const auto z : d.zeros) gain /= (w_d - z);
  if (!std::isfinite(gain.real()) || gain.real() == 0.0) {
    throw InputError(
        "c2d (matched): the discrete gain cannot be matched at z = " + std::to_string(w_d) +
        " because a pole or zero aliases onto it (a pole or "
        "zero with imaginary part a multiple of 2 pi/T)");
  }
  d.gain = gain.real();
  return to_transfer_function(d);
}

}  // namespace

TransferFunction c2d(const TransferFunction& tf, double period_s, DiscretizationMethod method,
                     double prewarp_rad_s) {
  detail::check_c2d_request(tf.is_discrete(), period_s, method, prewarp_rad_s);
  const double T = period_s;
  const Eigen::Vector2d z_minus_1(1.0, -1.0);
  switch (method) {
    case DiscretizationMethod::zoh:
    case DiscretizationMethod::foh:
    case DiscretizationMethod::impulse:
      return to_transfer_function(c2d(to_state_space(tf), T, method));
    case DiscretizationMethod::tustin:
    case DiscretizationMethod::tustin_prewarp: {
      const double k = detail::bilinear_constant(T, method, prewarp_rad_s);
      return substitute(tf, k * z_minus_1, Eigen::Vector2d(1.0, 1.0), T);
    }
    case DiscretizationMethod::forward_euler:
      return substitute(tf, z_minus_1, Eigen::VectorXd::Constant(1, T), T);
    case DiscretizationMethod::backward_euler:
      return substitute(tf, z_minus_1, Eigen::Vector2d(T, 0.0), T);
    case DiscretizationMethod::matched:
      return matched(tf, T);
  }
  throw InputError("c2d: invalid DiscretizationMethod value");
}

TransferFunction d2c(const TransferFunction& tf, DiscretizationMethod method) {
  detail::check_d2c_request(tf.is_discrete(), method);
  const double T = tf.period_s;
  if (method == DiscretizationMethod::zoh) {
    return to_transfer_function(d2c(to_state_space(tf), method));
  }
  // z = (1 + s T/2) / (1 - s T/2).
  return substitute(tf, Eigen::Vector2d(T / 2.0, 1.0), Eigen::Vector2d(-T / 2.0, 1.0), 0.0);
}

}  // namespace cosim
