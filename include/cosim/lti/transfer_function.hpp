// SISO transfer functions, as num/den polynomials (descending powers of s, or of z when
// period_s > 0) and as zeros/poles/gain. Promises: every TransferFunction returned by this
// library is normalized (no leading zeros, den monic); connections do not cancel common
// factors (a pole-zero cancellation stays visible in the result).
#pragma once

#include <complex>

#include <Eigen/Dense>

#include "cosim/lti/polynomial.hpp"

namespace cosim {

struct TransferFunction {
  Eigen::VectorXd num;    // numerator, descending powers
  Eigen::VectorXd den;    // denominator, descending powers, monic once normalized
  double period_s = 0.0;  // 0: continuous (variable s); > 0: discrete (variable z)

  bool is_discrete() const { return period_s > 0.0; }
};

// H = k prod(x - zeros) / prod(x - poles); k is the ratio of the leading coefficients.
struct ZeroPoleGain {
  Roots zeros;
  Roots poles;
  double gain = 1.0;
  double period_s = 0.0;
};

// Validated, normalized transfer function: trims leading zeros and divides by den's leading
// coefficient. Throws InputError for an empty or zero polynomial or a negative period.
TransferFunction make_transfer_function(const Eigen::VectorXd& num, const Eigen::VectorXd& den,
                                        double period_s = 0.0);

ZeroPoleGain to_zero_pole_gain(const TransferFunction& tf);
// Throws InputError when zeros or poles are not conjugate-closed (no real polynomial exists).
TransferFunction to_transfer_function(const ZeroPoleGain& zpk);

Roots poles(const TransferFunction& tf);
Roots zeros(const TransferFunction& tf);

std::complex<double> evaluate(const TransferFunction& tf, std::complex<double> point);

// Gain at s = 0 (continuous) or z = 1 (discrete). When den vanishes there (a pole at the point:
// for z = 1, |den(1)| <= 1e-10 sum|den_i|; for s = 0, den's constant term is exactly 0) the gain is
// +-infinity with the sign of num there (an integrator has infinite DC gain); throws InputError
// when num vanishes there too, because 0/0 depends on cancelling the common factor first.
double dc_gain(const TransferFunction& tf);

// a * b: a followed by b. Both must have the same period.
TransferFunction series(const TransferFunction& a, const TransferFunction& b);
// Negative feedback: forward / (1 + forward * back). Both must have the same period.
TransferFunction feedback(const TransferFunction& forward, const TransferFunction& back);
// Negative unity feedback: forward / (1 + forward).
TransferFunction unity_feedback(const TransferFunction& forward);

}  // namespace cosim
