// Step-response metrics of one logged run: how fast, how far past and how accurately the
// output y followed a step, computed from the log points (t, r, y, u) alone.
//
// Definitions (also in docs/metrics.md). y0 = y[0], y_final the final value given (the
// loop's steady state: analysis/final_value.hpp) or else y.back(), the step is
// dy = y_final - y0, and the progress of the step is p(t) = (y(t) - y0) / dy, so p goes
// 0 -> 1 whatever the step's sign. Between log points y is taken as linear.
//  - rise_time: t90 - t10, where tX is the first time p reaches X/100, linearly
//    interpolated between the last log point below and the first one at or above; NaN
//    when y never reaches 90 % of a given final value.
//  - settling_time_5 / settling_time_2: the last exit from the band |p - 1| <= 0.05
//    (0.02): the crossing of the band edge, linearly interpolated, between the last log
//    point outside the band and the next one. y[0] (p = 0) is always outside. Against
//    y.back() (p = 1, inside) both always exist, and a run that has not settled shows a
//    settling time close to its end; against a given final value they are NaN when the
//    run ends outside the band.
//  - peak, peak_time: the log point with the largest p (the first, if several), so a
//    sample, not interpolated. For a zero step, the log point farthest from y0.
//  - overshoot_pct: 100 (peak - y_final) / dy = 100 (p_max - 1), >= 0.
//  - steady_state_error: r.back() - y.back(), at the end of the run.
//  - iae: integral of |r - y| dt, by the trapezoidal rule on the log points.
//  - max_abs_u: max |u| over the log points.
// A zero step (y_final == y0 exactly) has no progress: rise time, settling times and
// overshoot are NaN.
#pragma once

#include <optional>
#include <span>

#include "cosim/engine/output_points.hpp"

namespace cosim {

// NaN where a metric does not exist (see the definitions above).
struct StepMetrics {
  double rise_time;           // s
  double settling_time_5;     // s
  double settling_time_2;     // s
  double overshoot_pct;       // %
  double peak;                // units of y
  double peak_time;           // s
  double steady_state_error;  // units of y
  double iae;                 // units of y times s
  double max_abs_u;           // units of u
};

// t_s strictly increasing and finite; all four spans of one length >= 2 with finite
// values, and final_value finite. Throws InputError otherwise.
StepMetrics compute_step_metrics(std::span<const double> t_s, std::span<const double> r,
                                 std::span<const double> y, std::span<const double> u,
                                 std::optional<double> final_value = std::nullopt);
// The same, read from the points in one pass (after their first and last point), with
// memory that does not grow with their number.
StepMetrics compute_step_metrics(const OutputPoints& points,
                                 std::optional<double> final_value = std::nullopt);

}  // namespace cosim
