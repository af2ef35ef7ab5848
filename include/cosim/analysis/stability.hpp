// Whether a finished run's closed loop is stable, by two witnesses:
//  - the linear loop's poles (loop_poles): exact for the loop's models, when it has them;
//  - the trace: the tracking error |r - y| keeps growing over the second half of the run,
//    its peak over the last quarter above twice the third quarter's, which is above twice
//    the second's. A stable loop's error decays or settles; a disturbance late in the run
//    makes one quarter jump, not two in a row.
// Either witness saying unstable makes the run unstable, and then no metric of its trace
// means anything (evaluate_run reports them undefined and fails every spec). An open loop
// has no verdict: its plant may drift by design (an integrator, a ramp input).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>

#include "cosim/analysis/loop_poles.hpp"
#include "cosim/engine/output_points.hpp"

namespace cosim {

class ScenarioRun;

// The peaks of |r - y| over each quarter of the run.
struct ErrorGrowth {
  double quarter_peaks[4];

  bool grows() const;  // NaN or infinite peaks count as growth
};

// None for fewer than 8 log points (too few to tell quarters apart).
std::optional<ErrorGrowth> error_growth(const OutputPoints& points);

struct Stability {
  bool closed_loop = false;       // false: no controller, so no verdict
  std::optional<LoopPoles> loop;  // the linear loop's poles, when it has a linear model
  std::string no_model;           // why it has none, when that is known (several controllers)
  std::optional<ErrorGrowth> trace;

  bool unstable_poles() const { return loop && !loop->stable(); }
  bool diverging_trace() const { return closed_loop && trace && trace->grows(); }
  bool stable() const { return !unstable_poles() && !diverging_trace(); }
  // "closed loop stable (largest |z| = 0.9321)", "closed loop UNSTABLE (pole 1.02+0.3j,
  // |z| = 1.063)", "closed loop UNSTABLE (the tracking error grows: ...)"; "" in open loop.
  std::string verdict() const;
  nlohmann::json to_json() const;
};

// The loop's poles alone, before (or without) a run: what compare reports for a variant
// whose simulation failed.
Stability loop_stability(const ScenarioRun& run);
// Both witnesses, once run.run() has filled its trace.
Stability run_stability(const ScenarioRun& run);

}  // namespace cosim
