// The value a run's output settles to: what the step metrics measure the step's progress
// against (rise time, settling times, overshoot; docs/metrics.md).
//
// When the loop is linear and stable and every input ends constant, it is the linear loop's
// steady state for the inputs' values at the end of the run (the set-point's, the
// disturbances', the sensor noise signal's): the value y tends to however long the run
// lasts, so a settling time does not depend on where the run stops. Otherwise it is the
// last logged value of y, and the reason says why.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cosim/analysis/stability.hpp"

namespace cosim {

class ScenarioRun;

struct FinalValue {
  double value;        // units of y
  bool exact;          // the linear loop's steady state; else the last logged y
  std::string reason;  // why it is not exact

  // What the step metrics take as given: the value when exact, else nothing (they read
  // the last log point of their own window).
  std::optional<double> exact_value() const;
  // "1 (the linear loop's steady state)", "0.998 (the last logged y: the sensor quantizes)".
  std::string text() const;
  // summary.json's final_value: {"value", "source": "linear_loop" | "last_log_point",
  // "reason" when not exact}.
  nlohmann::json to_json() const;
};

// stability: the run's (run_stability), which the steady state needs to be reached.
FinalValue final_value(const ScenarioRun& run, const Stability& stability);

}  // namespace cosim
