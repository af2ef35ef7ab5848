#include "cosim/lti/transfer_function.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim {
namespace {

// A polynomial value this small relative to the sum of its term magnitudes is a root there.
constexpr double kRootAtPointTolerance = 1e-10;

void require_same_period(const TransferFunction& a, const TransferFunction& b, const char* what) {
  if (a.period_s != b.period_s) {
    throw InputError(std::string(what) + ": cannot connect systems with different periods (" +
                     time_text(a.period_s) + " s and " + time_text(b.period_s) +
                     " s; 0 means continuous)");
  }
}

bool vanishes_at(const Eigen::VectorXd& p, double point) {
  double term_scale = 0.0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    term_scale += std::abs(p[i]) * std::pow(std::abs(point), static_cast<double>(p.size() - 1 - i));
  }
  return std::abs(poly_evaluate(p, point)) <= kRootAtPointTolerance * term_scale;
}

}  // namespace

TransferFunction make_transfer_function(const Eigen::VectorXd& num, const Eigen::VectorXd& den,
                                        double period_s) {
  if (num.size() == 0 || den.size() == 0) {
    throw InputError("transfer function: numerator and denominator need at least one coefficient");
  }
  if (!num.allFinite() || !den.allFinite()) {
    throw InputError("transfer function: coefficients must be finite numbers");
  }
  if (!(period_s >= 0.0) || !std::isfinite(period_s)) {
    throw InputError("transfer function: period must be 0 (continuous) or positive, got " +
                     time_text(period_s) + " s");
  }
  const Eigen::VectorXd d = poly_trim(den);
  if (d.size() == 1 && d[0] == 0.0) {
    throw InputError("transfer function: the denominator is the zero polynomial");
  }
  return TransferFunction{poly_trim(num) / d[0], d / d[0], period_s};
}

ZeroPoleGain to_zero_pole_gain(const TransferFunction& tf) {
  const Eigen::VectorXd num = poly_trim(tf.num);
  const Eigen::VectorXd den = poly_trim(tf.den);
  const bool zero_numerator = num.size() == 1 && num[0] == 0.0;
  return ZeroPoleGain{zero_numerator ? Roots{} : poly_roots(num), poly_roots(den), num[0] / den[0],
                      tf.period_s};
}

TransferFunction to_transfer_function(const ZeroPoleGain& zpk) {
  return make_transfer_function(zpk.gain * poly_from_roots(zpk.zeros), poly_from_roots(zpk.poles),
                                zpk.period_s);
}

Roots poles(const TransferFunction& tf) { return poly_roots(tf.den); }

Roots zeros(const TransferFunction& tf) {
  const Eigen::VectorXd num = poly_trim(tf.num);
  if (num.size() == 1 && num[0] == 0.0) return {};  // H = 0 has no zeros worth listing
  return poly_roots(num);
}

std::complex<double> evaluate(const TransferFunction& tf, std::complex<double> point) {
  return poly_evaluate(tf.num, point) / poly_evaluate(tf.den, point);
}

double dc_gain(const TransferFunction& tf) {
  const double point = tf.is_discrete() ? 1.0 : 0.0;
  const bool pole_there = vanishes_at(tf.den, point);
  if (!pole_there) return evaluate(tf, point).real();
  if (vanishes_at(tf.num, point)) {
    throw InputError(std::string("dc_gain: numerator and denominator both vanish at ") +
                     (tf.is_discrete() ? "z = 1" : "s = 0") +
                     " (0/0); cancel the common factor first");
  }
  const double sign = poly_evaluate(tf.num, point).real() > 0.0 ? 1.0 : -1.0;
  return sign * std::numeric_limits<double>::infinity();
}

TransferFunction series(const TransferFunction& a, const TransferFunction& b) {
  require_same_period(a, b, "series");
  return make_transfer_function(poly_multiply(a.num, b.num), poly_multiply(a.den, b.den),
                                a.period_s);
}

TransferFunction feedback(const TransferFunction& forward, const TransferFunction& back) {
  require_same_period(forward, back, "feedback");
  // G/(1+GH) with G = nG/dG, H = nH/dH is nG dH / (dG dH + nG nH).
  return make_transfer_function(
      poly_multiply(forward.num, back.den),
      poly_add(poly_multiply(forward.den, back.den), poly_multiply(forward.num, back.num)),
      forward.period_s);
}

TransferFunction unity_feedback(const TransferFunction& forward) {
  return feedback(forward, TransferFunction{Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1),
                                            forward.period_s});
}

}  // namespace cosim
