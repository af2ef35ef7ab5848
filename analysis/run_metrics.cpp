#include "cosim/analysis/run_metrics.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>

#include "cosim/analysis/frequency_specs.hpp"
#include "cosim/analysis/loop_gain.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "cosim/engine/band_metrics.hpp"

namespace cosim {

namespace {

bool is_parameterized(const SpecCheck& spec) {
  return spec.band || spec.after_s || is_frequency_spec(spec);
}

// The shortest text that reads back as v.
std::string shortest(double v) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), v).ptr;
  return {text.data(), end};
}

double parameterized_value(const SpecCheck& spec, std::span<const double> t_s,
                           std::span<const double> r, std::span<const double> y,
                           const std::optional<TransferFunction>& loop_gain) {
  if (is_frequency_spec(spec)) {
    return loop_gain ? evaluate_frequency_spec(spec, *loop_gain).value
                     : std::numeric_limits<double>::quiet_NaN();
  }
  if (spec.band) return time_in_band(t_s, r, y, *spec.band);
  return peak_deviation_after(t_s, r, y, *spec.after_s);  // disturbance_peak, noise_peak
}

}  // namespace

std::string metric_label(const SpecCheck& spec) {
  if (spec.band) return spec.metric + "(band=" + shortest(*spec.band) + ")";
  if (spec.after_s) return spec.metric + "(after=" + shortest(*spec.after_s) + ")";
  if (spec.above_rad_s || spec.below_rad_s) {
    std::string range;
    if (spec.above_rad_s) range = "above=" + shortest(*spec.above_rad_s);
    if (spec.below_rad_s)
      range += (range.empty() ? "" : ",") + ("below=" + shortest(*spec.below_rad_s));
    return spec.metric + "(" + range + ")";
  }
  return spec.metric;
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
                               const std::optional<TransferFunction>& loop_gain) {
  RunMetrics m{compute_step_metrics(t_s, r, y, u),
               compute_tracking_metrics(t_s, r, y, scenario.setpoint->sinusoid_omega_rad_per_s()),
               {}};
  for (const SpecCheck& spec : scenario.specs) {
    const std::string label = metric_label(spec);
    const bool known = std::any_of(m.parameterized.begin(), m.parameterized.end(),
                                   [&](const LabelledMetric& l) { return l.label == label; });
    if (is_parameterized(spec) && !known)
      m.parameterized.push_back({label, parameterized_value(spec, t_s, r, y, loop_gain)});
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

bool RunEvaluation::all_specs_pass() const {
  return std::all_of(verdicts.begin(), verdicts.end(), [](const SpecVerdict& v) { return v.pass; });
}

RunEvaluation evaluate_run(const ScenarioRun& run) {
  const MemoryLog& log = run.trace();
  const std::optional<LoopGain> gain = loop_gain(run);
  RunEvaluation e;
  e.metrics = compute_run_metrics(run.scenario(), log.t_s, log.r, log.y, log.u,
                                  gain ? std::optional(gain->L) : std::nullopt);
  e.verdicts = check_specs(run.scenario().specs, e.metrics);
  return e;
}

}  // namespace cosim
