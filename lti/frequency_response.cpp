#include "cosim/lti/frequency_response.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "cosim/core/error.hpp"

namespace cosim {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// arg(x - r) [rad] for x = j w or x = exp(j theta), theta = w T, continuous in w >= 0.
// The principal arg of x - r jumps by 2 pi where x - r crosses the negative real axis (at
// z = -1 for a real root inside the unit circle, at w = Im r for a root in the right
// half-plane), so each case writes x - r as a constant times a factor whose real part
// stays >= 0 on the whole axis or circle, whose principal arg cannot jump:
//   s, Re r <= 0:  x - r itself,     Re = -Re r;
//   s, Re r > 0:   -r (r - x) / r,   Re(r - x) = Re r;
//   z, |r| < 1:    x (1 - r / x),    Re >= 1 - |r|, arg x = theta;
//   z, |r| >= 1:   -r (1 - x / r),   Re >= 1 - 1 / |r|.
// At w = 0 a real root's term is the principal value and a conjugate pair's two terms sum
// to their principal values' sum: only the jumps change.
double continuous_factor_phase(std::complex<double> x, double theta, std::complex<double> r,
                               bool discrete) {
  if (!discrete) {
    if (r.real() <= 0.0) return std::arg(x - r);
    return std::arg(-r) + std::arg(r - x) - std::arg(r);
  }
  if (std::abs(r) < 1.0) return theta + std::arg(1.0 - r / x);
  return std::arg(-r) + std::arg(1.0 - x / r);
}

}  // namespace

std::vector<double> logspace(double first_decade, double last_decade, std::size_t count) {
  if (count < 2 || !(last_decade > first_decade)) {
    throw InputError("logspace: need at least 2 points and last decade > first decade (got " +
                     std::to_string(count) + " points, decades " + std::to_string(first_decade) +
                     " to " + std::to_string(last_decade) + ")");
  }
  std::vector<double> values(count);
  const double step = (last_decade - first_decade) / static_cast<double>(count - 1);
  for (std::size_t i = 0; i < count; ++i) {
    values[i] = std::pow(10.0, first_decade + step * static_cast<double>(i));
  }
  return values;
}

FrequencyEvaluator::FrequencyEvaluator(const TransferFunction& tf)
    : tf_(make_transfer_function(tf.num, tf.den, tf.period_s)), zpk_(to_zero_pole_gain(tf_)) {}

std::complex<double> FrequencyEvaluator::point(double w_rad_s) const {
  return tf_.is_discrete() ? std::polar(1.0, w_rad_s * tf_.period_s)
                           : std::complex<double>(0.0, w_rad_s);
}

std::complex<double> FrequencyEvaluator::value(double w_rad_s) const {
  return evaluate(tf_, point(w_rad_s));
}

double FrequencyEvaluator::phase_deg(double w_rad_s) const {
  const std::complex<double> x = point(w_rad_s);
  const double theta = w_rad_s * tf_.period_s;
  const bool discrete = tf_.is_discrete();
  double branch = zpk_.gain < 0.0 ? 180.0 : 0.0;
  for (const auto z : zpk_.zeros)
    branch += continuous_factor_phase(x, theta, z, discrete) * kDegPerRad;
  for (const auto p : zpk_.poles)
    branch -= continuous_factor_phase(x, theta, p, discrete) * kDegPerRad;
  const double exact = std::arg(value(w_rad_s)) * kDegPerRad;
  return branch + std::remainder(exact - branch, 360.0);
}

FrequencyResponse frequency_response(const TransferFunction& tf,
                                     const std::vector<double>& frequency_rad_s) {
  const FrequencyEvaluator evaluator(tf);
  FrequencyResponse response;
  response.frequency_rad_s = frequency_rad_s;
  for (const double w : frequency_rad_s) {
    const double magnitude = std::abs(evaluator.value(w));
    response.magnitude.push_back(magnitude);
    response.magnitude_db.push_back(20.0 * std::log10(magnitude));
    response.phase_deg.push_back(evaluator.phase_deg(w));
  }
  return response;
}

}  // namespace cosim
