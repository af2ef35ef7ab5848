#include "cosim/analysis/stability.hpp"

#include <algorithm>
#include <cmath>

#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

bool ErrorGrowth::grows() const {
  const double* q = quarter_peaks;
  return !(q[3] <= 2.0 * q[2]) && !(q[2] <= 2.0 * q[1]);
}

std::optional<ErrorGrowth> error_growth(const OutputPoints& points) {
  if (points.size() < 8) return std::nullopt;
  const double t0 = points.first().t_s;
  const double span = points.last().t_s - t0;
  ErrorGrowth g{{0.0, 0.0, 0.0, 0.0}};
  for_each_point(points, [&](const OutputPoint& p) {
    const auto quarter =
        std::min<std::size_t>(3, static_cast<std::size_t>(4.0 * (p.t_s - t0) / span));
    const double e = std::abs(p.r - p.y);
    // NaN propagates: a peak that is NaN stays NaN and counts as growth.
    if (!(e <= g.quarter_peaks[quarter])) g.quarter_peaks[quarter] = e;
  });
  return g;
}

std::string Stability::verdict() const {
  if (!closed_loop) return "";
  if (unstable_poles()) return loop->verdict();
  if (diverging_trace()) {
    return "closed loop UNSTABLE (the tracking error grows: its peak is " +
           number_text(trace->quarter_peaks[1]) + ", " + number_text(trace->quarter_peaks[2]) +
           ", " + number_text(trace->quarter_peaks[3]) +
           " over the second, third and last quarters of the run)";
  }
  if (!loop) {
    return "closed loop stable (the tracking error does not grow; no linear model" +
           (no_model.empty() ? "" : ": " + no_model) + ")";
  }
  return loop->verdict();
}

nlohmann::json Stability::to_json() const {
  if (!closed_loop) return nullptr;
  return {{"stable", stable()},
          {"unstable_poles", unstable_poles()},
          {"diverging_trace", diverging_trace()},
          {"verdict", verdict()}};
}

Stability loop_stability(const ScenarioRun& run) {
  Stability s;
  s.closed_loop = run.scenario().controller.has_value();
  if (!run.discrete() && run.linear_loop().lifted()) {
    // Several controllers, or a sensor's own ticks: the lifted loop's poles, or why there
    // are none.
    MultirateLoopPoles lifted = multirate_loop_poles(run.linear_loop());
    s.loop = std::move(lifted.poles);
    s.no_model = std::move(lifted.refusal);
  } else {
    s.loop = loop_poles(run);
  }
  return s;
}

Stability run_stability(const ScenarioRun& run) {
  Stability s = loop_stability(run);
  s.trace = error_growth(run.points());
  return s;
}

}  // namespace cosim
