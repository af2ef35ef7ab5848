// Metrics a spec parameterizes, computed from the log points (t, r, y) alone (definitions
// also in docs/metrics.md). Between log points y is taken as linear, as in step_metrics.
//  - time_in_band(band): the time from which |y - r_final| <= band holds to the end of
//    the run, r_final = r.back(): the band-edge crossing after the last log point outside
//    the band, linearly interpolated; t[0] when no point is outside, NaN when the last
//    point is.
//  - peak_deviation_after(after): max |y - r| over the log points with t >= after (a
//    sample, not interpolated): the deviation a disturbance or the sensor noise causes
//    once the set-point transient is over; NaN when no log point is that late.
#pragma once

#include <span>

#include "cosim/engine/output_points.hpp"

namespace cosim {

// Spans of one length >= 1, t_s increasing (as compute_step_metrics checks); band > 0.
double time_in_band(std::span<const double> t_s, std::span<const double> r,
                    std::span<const double> y, double band);

double peak_deviation_after(std::span<const double> t_s, std::span<const double> r,
                            std::span<const double> y, double after_s);

// The same, read from the points in one pass (after their last point).
double time_in_band(const OutputPoints& points, double band);
double peak_deviation_after(const OutputPoints& points, double after_s);

}  // namespace cosim
