// How a sinusoidal set-point is tracked: the phase lag of the output behind the
// set-point and the amplitude ratio, from least-squares fits of
// a sin(w t) + b cos(w t) + c to both over the steady part of the run (its second half,
// cut to a whole number of periods when it holds one or more). NaN when the set-point is
// not a sinusoid.
#pragma once

#include <optional>
#include <span>

#include "cosim/engine/output_points.hpp"

namespace cosim {

struct TrackingMetrics {
  double phase_lag_deg;    // arg r - arg y, wrapped to (-180, 180]; > 0 when y lags
  double amplitude_ratio;  // |y| / |r| of the fitted sinusoids
};

TrackingMetrics compute_tracking_metrics(std::span<const double> t_s, std::span<const double> r,
                                         std::span<const double> y,
                                         std::optional<double> omega_rad_per_s);
// The same, read from the points in one pass (after their first and last point).
TrackingMetrics compute_tracking_metrics(const OutputPoints& points,
                                         std::optional<double> omega_rad_per_s);

}  // namespace cosim
