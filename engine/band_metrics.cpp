#include "cosim/engine/band_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cosim {

double time_in_band(std::span<const double> t_s, std::span<const double> r,
                    std::span<const double> y, double band) {
  return time_in_band(ColumnPoints(t_s, r, y), band);
}

double time_in_band(const OutputPoints& points, double band) {
  const double target = points.last().r;
  const auto outside = [&](const OutputPoint& p) { return std::abs(p.y - target) > band; };
  double entry_s = points.first().t_s;  // when no point is outside
  bool previous_outside = false;
  OutputPoint previous{};
  for_each_point(points, [&](const OutputPoint& p) {
    const bool out = outside(p);
    if (previous_outside && !out) {
      // previous is outside and p inside: interpolate to the edge previous was beyond.
      const double edge = previous.y > target ? target + band : target - band;
      entry_s = previous.t_s + (edge - previous.y) / (p.y - previous.y) * (p.t_s - previous.t_s);
    }
    previous_outside = out;
    previous = p;
  });
  return previous_outside ? std::numeric_limits<double>::quiet_NaN() : entry_s;
}

double peak_deviation_after(std::span<const double> t_s, std::span<const double> r,
                            std::span<const double> y, double after_s) {
  return peak_deviation_after(ColumnPoints(t_s, r, y), after_s);
}

double peak_deviation_after(const OutputPoints& points, double after_s) {
  double peak = std::numeric_limits<double>::quiet_NaN();
  for_each_point(points, [&](const OutputPoint& p) {
    if (p.t_s < after_s) return;
    const double deviation = std::abs(p.y - p.r);
    peak = std::isnan(peak) ? deviation : std::max(peak, deviation);
  });
  return peak;
}

}  // namespace cosim
