// The standard normal distribution's CDF and quantile, for drawing normal, log-normal and
// truncated normal values by inversion from one uniform number (a counter-based draw has
// one number per key and run; inversion needs no second one nor a rejection loop).
#pragma once

namespace cosim {

// Phi(x) = P(Z <= x) for Z ~ N(0, 1), from std::erfc (accurate in both tails).
double normal_cdf(double x);

// Phi^-1(p) for 0 < p < 1: Acklam's rational approximation refined by one Halley step
// on normal_cdf, to about 1e-15 relative.
double normal_quantile(double p);

// The normal N(mean, std^2) truncated to [lo, hi] (lo < hi, std > 0) at the uniform draw
// u in (0, 1), by inversion: u mapped onto [Phi(a), Phi(b)] of the standardized bounds.
double truncated_normal_quantile(double mean, double std, double lo, double hi, double u);

}  // namespace cosim
