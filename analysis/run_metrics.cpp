#include "cosim/analysis/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "cosim/analysis/cascade_loop_gains.hpp"
#include "cosim/analysis/frequency_specs.hpp"
#include "cosim/analysis/loop_gain.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/engine/band_metrics.hpp"

namespace cosim {

namespace {

bool is_parameterized(const SpecCheck& spec) {
  return spec.band || spec.after_s || spec.from_s || spec.to_s || !spec.loop.empty() ||
         is_frequency_spec(spec);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The loop a spec is on, as its metrics read it: its points, and its reference when that
// is the set-point (null when it is a controller's held output).
struct LoopTrace {
  const OutputPoints& points;
  const Signal* setpoint;
  bool ends_with_run;  // the scenario's loop, whose exact final value the run may know
};

// Whether a controller's held output, as the points record it, makes at most one jump in
// them: a step, as is_step says of a signal.
bool holds_one_step(const OutputPoints& points) {
  std::size_t jumps = 0;
  double previous = points.first().r;
  for_each_point(points, [&](const OutputPoint& p) {
    if (p.r != previous) ++jumps;
    previous = p.r;
  });
  return jumps <= 1;
}

// The step and tracking metrics of the log points, from from_s to to_s of the run; the
// step metrics NaN when the reference is not a step there. The run's exact final value
// applies to the scenario's loop in a window that reaches the end of the run.
RunMetrics trace_metrics(const Scenario& scenario, const LoopTrace& loop, const OutputPoints& log,
                         double from_s, double to_s, std::optional<double> exact_final_value) {
  if (to_s < scenario.duration_s || !loop.ends_with_run) exact_final_value.reset();
  RunMetrics m{compute_step_metrics(log, exact_final_value),
               compute_tracking_metrics(
                   log, loop.setpoint ? loop.setpoint->sinusoid_omega_rad_per_s() : std::nullopt),
               {}};
  // A ramp, a sinusoid or a staircase has no one step to rise to or settle at.
  if (loop.setpoint ? !is_step(*loop.setpoint, from_s, to_s) : !holds_one_step(log)) {
    m.step.rise_time = m.step.settling_time_5 = m.step.settling_time_2 = kNaN;
    m.step.overshoot_pct = m.step.peak = m.step.peak_time = kNaN;
  }
  return m;
}

// A frequency-domain spec on the scenario's loop gain, or on its loop's in a cascade; a
// return difference's on its controller's.
double frequency_value(const SpecCheck& spec, const std::optional<TransferFunction>& loop_gain,
                       const NamedLoops& loops) {
  if (is_return_difference_spec(spec)) {
    const std::optional<double> s =
        loops.least_singular_value ? loops.least_singular_value(spec.loop) : std::nullopt;
    return s.value_or(kNaN);
  }
  const std::optional<TransferFunction> L =
      !names_loop(spec)
          ? loop_gain
          : (loops.loop_gain ? loops.loop_gain(spec.loop, spec.command) : std::nullopt);
  return L ? evaluate_frequency_spec(spec, *L).value : kNaN;
}

double trace_value(const Scenario& scenario, const SpecCheck& spec, const LoopTrace& loop,
                   std::optional<double> exact_final_value) {
  const double from_s = spec.from_s.value_or(0.0), to_s = spec.to_s.value_or(scenario.duration_s);
  const WindowPoints log(loop.points, from_s, to_s);
  if (log.size() < 2) return kNaN;  // a window between two log points
  if (spec.band) return time_in_band(log, *spec.band);
  if (spec.after_s) return peak_deviation_after(log, *spec.after_s);
  return *find_metric(trace_metrics(scenario, loop, log, from_s, to_s, exact_final_value),
                      spec.metric);
}

// The loop `name` of the scenario ("" its own) over its points.
LoopTrace loop_trace(const Scenario& scenario, const std::string& name, const NamedLoops& loops,
                     const OutputPoints& points) {
  if (name.empty()) return {points, scenario.setpoint.get(), true};
  const auto& outer = scenario.outer_controllers;
  const auto c = std::find_if(outer.begin(), outer.end(),
                              [&](const ControllerSpec& o) { return o.name == name; });
  const ControllerSpec& controller = c != outer.end() ? *c : *scenario.controller;
  // A loop from the set-point to plant.output is the scenario's (a cascade's outermost).
  const bool follows_setpoint = controller.reference.empty();
  const bool reads_output =
      controller.feedback.empty() || controller.feedback == scenario.plant.output.value;
  return {loops.points(name), follows_setpoint ? scenario.setpoint.get() : nullptr,
          follows_setpoint && reads_output};
}

// The same metrics, each NaN.
RunMetrics undefined_metrics(RunMetrics m) {
  m.step = {kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
  m.tracking = {kNaN, kNaN};
  for (LabelledMetric& l : m.parameterized) l.value = kNaN;
  return m;
}

}  // namespace

std::string metric_label(const SpecCheck& spec) {
  std::vector<std::string> parameters;
  if (!spec.loop.empty()) parameters.push_back("loop=" + spec.loop);
  if (!spec.command.empty()) parameters.push_back("command=" + spec.command);
  if (spec.band) parameters.push_back("band=" + exact_number_text(*spec.band));
  if (spec.after_s) parameters.push_back("after=" + exact_number_text(*spec.after_s));
  if (spec.above_rad_s) parameters.push_back("above=" + exact_number_text(*spec.above_rad_s));
  if (spec.below_rad_s) parameters.push_back("below=" + exact_number_text(*spec.below_rad_s));
  if (spec.from_s) parameters.push_back("from=" + exact_number_text(*spec.from_s));
  if (spec.to_s) parameters.push_back("to=" + exact_number_text(*spec.to_s));
  if (parameters.empty()) return spec.metric;
  return spec.metric + "(" + joined(parameters, ",") + ")";
}

std::vector<std::string> reported_metric_names(const Scenario& scenario) {
  std::vector<std::string> names = spec_metric_names();
  for (const SpecCheck& spec : scenario.specs) {
    const std::string label = metric_label(spec);
    if (is_parameterized(spec) && std::find(names.begin(), names.end(), label) == names.end())
      names.push_back(label);
  }
  return names;
}

std::vector<std::string> reported_metric_names(const RunMetrics& m) {
  std::vector<std::string> names = spec_metric_names();
  for (const LabelledMetric& l : m.parameterized) names.push_back(l.label);
  return names;
}

RunMetrics compute_run_metrics(const Scenario& scenario, std::span<const double> t_s,
                               std::span<const double> r, std::span<const double> y,
                               std::span<const double> u,
                               const std::optional<TransferFunction>& loop_gain,
                               std::optional<double> exact_final_value, const NamedLoops& loops) {
  return compute_run_metrics(scenario, ColumnPoints(t_s, r, y, u), loop_gain, exact_final_value,
                             loops);
}

RunMetrics compute_run_metrics(const Scenario& scenario, const OutputPoints& log,
                               const std::optional<TransferFunction>& loop_gain,
                               std::optional<double> exact_final_value, const NamedLoops& loops) {
  const LoopTrace own = loop_trace(scenario, "", loops, log);
  RunMetrics m = trace_metrics(scenario, own, log, 0.0, scenario.duration_s, exact_final_value);
  for (const SpecCheck& spec : scenario.specs) {
    const std::string label = metric_label(spec);
    const bool known = std::any_of(m.parameterized.begin(), m.parameterized.end(),
                                   [&](const LabelledMetric& l) { return l.label == label; });
    if (!is_parameterized(spec) || known) continue;
    m.parameterized.push_back(
        {label, is_frequency_spec(spec)
                    ? frequency_value(spec, loop_gain, loops)
                    : trace_value(scenario, spec, loop_trace(scenario, spec.loop, loops, log),
                                  exact_final_value)});
  }
  return m;
}

std::optional<double> find_metric(const RunMetrics& metrics, const std::string& name) {
  const StepMetrics& m = metrics.step;
  if (name == "rise_time") return m.rise_time;
  if (name == "settling_time_5") return m.settling_time_5;
  if (name == "settling_time_2") return m.settling_time_2;
  if (name == "overshoot_pct") return m.overshoot_pct;
  if (name == "peak") return m.peak;
  if (name == "peak_time") return m.peak_time;
  if (name == "steady_state_error") return m.steady_state_error;
  if (name == "iae") return m.iae;
  if (name == "max_abs_u") return m.max_abs_u;
  if (name == "phase_lag_deg") return metrics.tracking.phase_lag_deg;
  if (name == "amplitude_ratio") return metrics.tracking.amplitude_ratio;
  for (const LabelledMetric& l : metrics.parameterized) {
    if (l.label == name) return l.value;
  }
  return std::nullopt;
}

double metric_value(const RunMetrics& metrics, const std::string& name) {
  const std::optional<double> value = find_metric(metrics, name);
  if (!value) throw Error("unknown metric '" + name + "'");
  return *value;
}

std::vector<SpecVerdict> check_specs(const std::vector<SpecCheck>& specs, const RunMetrics& m) {
  std::vector<SpecVerdict> verdicts;
  for (const SpecCheck& spec : specs) {
    const double value = metric_value(m, metric_label(spec));
    verdicts.push_back({spec, value, spec.passes(value)});
  }
  return verdicts;
}

const char* status_name(RunStatus status) {
  switch (status) {
    case RunStatus::failed:
      return "failed";
    case RunStatus::unstable:
      return "unstable";
    case RunStatus::spec_failed:
      return "spec_failed";
    case RunStatus::ok:
      return "ok";
  }
  return "ok";
}

bool RunEvaluation::all_specs_pass() const {
  return std::all_of(verdicts.begin(), verdicts.end(), [](const SpecVerdict& v) { return v.pass; });
}

RunStatus RunEvaluation::status() const {
  if (!stability.stable()) return RunStatus::unstable;
  return all_specs_pass() ? RunStatus::ok : RunStatus::spec_failed;
}

NamedLoops named_loops(const ScenarioRun& run) {
  const Scenario& s = run.scenario();
  const auto any_spec = [&](auto reads) {
    return std::any_of(s.specs.begin(), s.specs.end(), reads);
  };
  const bool reads_differences = any_spec(is_return_difference_spec);
  // Every loop's gain at once (each is a lifting of the loops inside it), and every return
  // difference, kept by the lookups; only when a spec reads one.
  const bool reads_gains = any_spec([](const SpecCheck& spec) {
    return names_loop(spec) && is_frequency_spec(spec) && !is_return_difference_spec(spec);
  });
  if (s.outer_controllers.empty() && !reads_differences && !reads_gains) return {};
  auto gains = std::make_shared<const std::vector<CascadeLoopGain>>(
      reads_gains ? cascade_loop_gains(run.linear_loop()) : std::vector<CascadeLoopGain>());
  auto differences = std::make_shared<const std::vector<ReturnDifference>>(
      reads_differences ? return_differences(run.linear_loop()) : std::vector<ReturnDifference>());
  return {[&run](const std::string& loop) -> const OutputPoints& { return run.loop_points(loop); },
          [gains](const std::string& loop,
                  const std::string& command) -> std::optional<TransferFunction> {
            for (const CascadeLoopGain& g : *gains) {
              if (g.name == loop && g.command == command && g.gain) return g.gain->L;
            }
            return std::nullopt;
          },
          [differences](const std::string& loop) -> std::optional<double> {
            for (const ReturnDifference& d : *differences) {
              if (d.name == loop) return d.least_singular_value;
            }
            return std::nullopt;
          }};
}

RunEvaluation evaluate_run(const ScenarioRun& run) {
  const std::optional<LoopGain> gain = loop_gain(run);
  RunEvaluation e;
  e.stability = run_stability(run);
  e.final_value = final_value(run, e.stability);
  e.metrics = compute_run_metrics(run.scenario(), run.points(),
                                  gain ? std::optional(gain->L) : std::nullopt,
                                  e.final_value.exact_value(), named_loops(run));
  // An unstable loop's overshoot, settling time or margins describe nothing that will
  // happen: reported as undefined, so that every spec on them fails.
  if (!e.stability.stable()) e.metrics = undefined_metrics(e.metrics);
  e.verdicts = check_specs(run.scenario().specs, e.metrics);
  return e;
}

}  // namespace cosim
