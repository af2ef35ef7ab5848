// Frequency response of SISO transfer functions: H(j w) for continuous ones, H(exp(j w T)) for
// discrete ones, as magnitude (absolute and dB) and unwrapped phase in degrees.
// Unwrapping convention: the phase is the sum of the factor phases arg(k) + sum arg(x - z_i)
// - sum arg(x - p_i), each in (-180, 180], corrected to the exact arg of num/den by a multiple
// of 360. It is continuous in w (away from poles/zeros on the jw axis / unit circle) and does
// not depend on the grid: 1/s^3 is -270 deg, K/(s(s+1)) goes from -90 to -180 deg.
#pragma once

#include <complex>
#include <cstddef>
#include <vector>

#include "cosim/lti/transfer_function.hpp"

namespace cosim {

// Values 10^first_decade ... 10^last_decade, count points equally spaced in log (numpy's
// logspace). Throws InputError for count < 2 or last_decade <= first_decade.
std::vector<double> logspace(double first_decade, double last_decade, std::size_t count);

// Evaluates one transfer function at many frequencies (roots computed once).
class FrequencyEvaluator {
 public:
  explicit FrequencyEvaluator(const TransferFunction& tf);

  // H(j w) or H(exp(j w T)), w in rad/s.
  std::complex<double> value(double w_rad_s) const;
  // Unwrapped phase in degrees (convention above).
  double phase_deg(double w_rad_s) const;

  const TransferFunction& transfer_function() const { return tf_; }
  const ZeroPoleGain& zero_pole_gain() const { return zpk_; }

 private:
  std::complex<double> point(double w_rad_s) const;

  TransferFunction tf_;
  ZeroPoleGain zpk_;
};

struct FrequencyResponse {
  std::vector<double> frequency_rad_s;
  std::vector<double> magnitude;     // |H|
  std::vector<double> magnitude_db;  // 20 log10 |H|
  std::vector<double> phase_deg;     // unwrapped
};

FrequencyResponse frequency_response(const TransferFunction& tf,
                                     const std::vector<double>& frequency_rad_s);

}  // namespace cosim
