// What a finished run is judged by: every metric of its trace (step, tracking and the
// parameterized ones its specs ask for), the frequency-domain metrics of its loop gain, and
// each spec's verdict on them (docs/metrics.md).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cosim/analysis/final_value.hpp"
#include "cosim/analysis/stability.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/engine/step_metrics.hpp"
#include "cosim/engine/tracking_metrics.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

// A parameterized metric as a spec asks for it, under the name it is reported by.
struct LabelledMetric {
  std::string label;  // metric_label() of the spec
  double value;
};

// Every metric a run reports (spec_metric_names() lists them by name), and the
// parameterized ones its scenario's specs ask for.
struct RunMetrics {
  StepMetrics step;
  TrackingMetrics tracking;                   // NaN unless the set-point is a sinusoid
  std::vector<LabelledMetric> parameterized;  // one per distinct label, in spec order
};

// The metric's name, with the spec's parameter for a parameterized one:
// "time_in_band(band=0.5)", "disturbance_peak(after=2)".
std::string metric_label(const SpecCheck& spec);
// spec_metric_names() followed by the labels of the scenario's parameterized specs.
std::vector<std::string> reported_metric_names(const Scenario& scenario);

// The loops of a cascade by their controllers' names, for the specs that name a loop
// (SpecCheck::loop): each loop's output points and its loop gain, broken at its command
// (analysis/cascade_loop_gains.hpp; empty when it has none).
struct NamedLoops {
  std::function<const OutputPoints&(const std::string& loop)> points;
  // The gain of controller `loop` broken at `command` ("" for a controller of one).
  std::function<std::optional<TransferFunction>(const std::string& loop,
                                                const std::string& command)>
      loop_gain;
  // The least singular value of the return difference of the controller with several
  // commands the spec names ("" for the single controller:); none without one.
  std::function<std::optional<double>(const std::string& loop)> least_singular_value = nullptr;
};

// The frequency-domain specs read loop_gain (loop_gain(run)); without one they are NaN.
// The step metrics measure progress against exact_final_value when given (final_value.hpp),
// else against the last logged y.
RunMetrics compute_run_metrics(const Scenario& scenario, std::span<const double> t_s,
                               std::span<const double> r, std::span<const double> y,
                               std::span<const double> u,
                               const std::optional<TransferFunction>& loop_gain = std::nullopt,
                               std::optional<double> exact_final_value = std::nullopt,
                               const NamedLoops& loops = {});
// The same, read from the points (a run's ScenarioRun::points()) in a few passes, with
// memory that does not grow with their number.
// A scenario whose specs name loops needs loops.
RunMetrics compute_run_metrics(const Scenario& scenario, const OutputPoints& points,
                               const std::optional<TransferFunction>& loop_gain = std::nullopt,
                               std::optional<double> exact_final_value = std::nullopt,
                               const NamedLoops& loops = {});

struct SpecVerdict {
  SpecCheck spec;
  double value;  // NaN when the metric does not exist for this run (then it fails)
  bool pass;
};

// name: one of reported_metric_names(); throws Error for any other.
double metric_value(const RunMetrics& m, const std::string& name);
// The same, empty for a name the run does not report (another scenario's label).
std::optional<double> find_metric(const RunMetrics& m, const std::string& name);
std::vector<SpecVerdict> check_specs(const std::vector<SpecCheck>& specs, const RunMetrics& m);

// The same names, read from the metrics a run of the scenario reports.
std::vector<std::string> reported_metric_names(const RunMetrics& m);

// How a run ended, worst first as a status names it: the simulation failed, the closed
// loop is unstable, a spec failed, or all is well.
enum class RunStatus { failed, unstable, spec_failed, ok };
// "failed", "unstable", "spec_failed", "ok": summary.json's status.
const char* status_name(RunStatus status);

// The metrics and verdicts of a run that has run. When its closed loop is unstable
// (stability), every metric is undefined (NaN) and every spec fails.
struct RunEvaluation {
  RunMetrics metrics;
  std::vector<SpecVerdict> verdicts;
  Stability stability;
  FinalValue final_value;  // what the step metrics were measured against

  bool all_specs_pass() const;
  RunStatus status() const;  // unstable, spec_failed or ok
};

class ScenarioRun;
// run's loops (ScenarioRun::loop_points, its cascade's loop gains); none for one loop.
NamedLoops named_loops(const ScenarioRun& run);
RunEvaluation evaluate_run(const ScenarioRun& run);

}  // namespace cosim
