#include "cosim/engine/band_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cosim {

double time_in_band(std::span<const double> t_s, std::span<const double> r,
                    std::span<const double> y, double band) {
  const double target = r.back();
  const auto outside = [&](std::size_t k) { return std::abs(y[k] - target) > band; };
  std::size_t k = y.size();
  while (k > 0 && !outside(k - 1)) --k;
  if (k == 0) return t_s.front();
  if (k == y.size()) return std::numeric_limits<double>::quiet_NaN();
  // y[k - 1] is outside and y[k] inside: interpolate to the edge y[k - 1] was beyond.
  const std::size_t last_out = k - 1;
  const double edge = y[last_out] > target ? target + band : target - band;
  return t_s[last_out] + (edge - y[last_out]) / (y[k] - y[last_out]) * (t_s[k] - t_s[last_out]);
}

double peak_deviation_after(std::span<const double> t_s, std::span<const double> r,
                            std::span<const double> y, double after_s) {
  double peak = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    if (t_s[k] < after_s) continue;
    const double deviation = std::abs(y[k] - r[k]);
    peak = std::isnan(peak) ? deviation : std::max(peak, deviation);
  }
  return peak;
}

}  // namespace cosim
