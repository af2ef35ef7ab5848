#include "cosim/lti/frequency_response.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "cosim/core/error.hpp"

namespace cosim {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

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
  double branch = zpk_.gain < 0.0 ? 180.0 : 0.0;
  for (const auto z : zpk_.zeros) branch += std::arg(x - z) * kDegPerRad;
  for (const auto p : zpk_.poles) branch -= std::arg(x - p) * kDegPerRad;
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
