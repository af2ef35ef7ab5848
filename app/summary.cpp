#include "app/summary.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "app/controller_text.hpp"
#include "cosim/core/text.hpp"
#include "cosim/version.hpp"

namespace cosim {

const char* solver_name(const SolverChoice& choice) { return choice.exact ? "exact" : "cvode"; }

nlohmann::json metrics_json(const RunMetrics& metrics) {
  nlohmann::json metric_map = nlohmann::json::object();
  for (const std::string& name : reported_metric_names(metrics)) {
    const double v = metric_value(metrics, name);
    metric_map[name] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  }
  return metric_map;
}

nlohmann::json specs_json(const std::vector<SpecVerdict>& verdicts) {
  nlohmann::json specs = nlohmann::json::array();
  for (const SpecVerdict& v : verdicts) {
    nlohmann::json spec{{"metric", v.spec.metric},
                        {v.spec.is_upper_bound ? "max" : "min", v.spec.bound},
                        {"value", std::isfinite(v.value) ? nlohmann::json(v.value) : nullptr},
                        {"pass", v.pass}};
    if (v.spec.band) spec["band"] = *v.spec.band;
    if (v.spec.after_s) spec["after"] = *v.spec.after_s;
    if (v.spec.above_rad_s) spec["above_rad_s"] = *v.spec.above_rad_s;
    if (v.spec.below_rad_s) spec["below_rad_s"] = *v.spec.below_rad_s;
    if (v.spec.from_s) spec["from"] = *v.spec.from_s;
    if (v.spec.to_s) spec["to"] = *v.spec.to_s;
    if (!v.spec.loop.empty()) spec["loop"] = v.spec.loop;
    specs.push_back(spec);
  }
  return specs;
}

nlohmann::json integrator_json(const RunStats& stats) {
  nlohmann::json j{{"steps", stats.integrator.steps},
                   {"rhs_evals", stats.integrator.rhs_evals},
                   {"reinits", stats.integrator.reinits}};
  // Only for a plant with events inside it, so that other summaries read as before.
  if (stats.integrator.crossings > 0 || stats.mode_changes > 0) {
    j["crossings"] = stats.integrator.crossings;
    j["mode_changes"] = stats.mode_changes;
  }
  if (stats.solver) {
    j["method"] = solver_name(*stats.solver);
    j["reason"] = stats.solver->reason;
  }
  return j;
}

namespace {

const char* action_name(const EventSpec& e) { return e.stops ? "stop" : "record"; }

// The scenario's threshold events (stats.events, in the same order) with their crossing
// times, and the one that ended the run (null when it ran to its duration).
void add_events_json(nlohmann::json& summary, const Scenario& scenario, const RunStats& stats) {
  nlohmann::json events = nlohmann::json::array();
  for (std::size_t i = 0; i < scenario.events.size(); ++i) {
    const EventSpec& e = scenario.events[i];
    events.push_back({{"name", e.name},
                      {"signal", e.signal},
                      {e.upward ? "above" : "below", e.level},
                      {"action", action_name(e)},
                      {"crossings_s", stats.events.at(i).times_s}});
  }
  summary["events"] = std::move(events);
  summary["stopped_by"] = stats.stopped_by ? nlohmann::json{{"event", stats.stopped_by->name},
                                                            {"time_s", stats.stopped_by->time_s}}
                                           : nlohmann::json(nullptr);
}

// The controllers with an execution time and what their computations did, in task order.
std::vector<std::pair<const ControllerSpec*, TaskOverruns>> timed_controllers(
    const Scenario& scenario, const RunStats& stats) {
  std::vector<std::pair<const ControllerSpec*, TaskOverruns>> timed;
  const std::vector<const ControllerSpec*> controllers = controllers_in_task_order(scenario);
  for (std::size_t task = 0; task < controllers.size() && task < stats.overruns.size(); ++task) {
    if (controllers[task]->execution.active())
      timed.emplace_back(controllers[task], stats.overruns[task]);
  }
  return timed;
}

std::string controller_label(const ControllerSpec& c) {
  return c.name.empty() ? "controller" : "controller '" + c.name + "'";
}

// A named sensor as the run reads it: its output, its ticks, filter, noise and step; the
// keys that do not apply are null.
nlohmann::json sensor_json(const SensorSpec& sensor) {
  const auto given = [](bool set, double value) {
    return set ? nlohmann::json(value) : nlohmann::json(nullptr);
  };
  return {{"name", sensor.name},
          {"output", sensor.output.value},
          {"period", given(sensor.period_s > 0.0, sensor.period_s)},
          {"offset", given(sensor.period_s > 0.0, sensor.offset_s)},
          {"anti_aliasing_cutoff_hz", given(sensor.anti_aliasing_cutoff_hz.has_value(),
                                            sensor.anti_aliasing_cutoff_hz.value_or(0.0))},
          {"noise_std", sensor.noise.std},
          {"noise_signal", sensor.noise.signal != nullptr},
          {"seed", sensor.noise.seed},
          {"quantization", sensor.quantization_step}};
}

// "shunt: motor.i at its readers' ticks, noise std 0.002 (seed 3)".
std::string sensor_text(const SensorSpec& sensor) {
  std::string text = sensor.name + ": " + sensor.output.value;
  text += sensor.period_s > 0.0
              ? ", every " + number_text(sensor.period_s) + " s" +
                    (sensor.offset_s > 0.0 ? " from " + number_text(sensor.offset_s) + " s" : "")
              : " at its readers' ticks";
  if (sensor.anti_aliasing_cutoff_hz) {
    text += ", anti-aliasing filter " + number_text(*sensor.anti_aliasing_cutoff_hz) + " Hz";
  }
  if (sensor.noise.signal) text += ", a noise signal";
  if (sensor.noise.std > 0.0) {
    text += ", noise std " + number_text(sensor.noise.std) + " (seed " +
            std::to_string(sensor.noise.seed) + ")";
  }
  if (sensor.quantization_step > 0.0) {
    text += ", quantization " + number_text(sensor.quantization_step);
  }
  return text;
}

}  // namespace

nlohmann::json summary_json(const Scenario& scenario, const RunEvaluation& evaluation,
                            const nlohmann::json& controller, const RunStats& stats) {
  nlohmann::json summary = {{"cosim_version", kVersion},
                            {"scenario", scenario.name},
                            {"status", status_name(evaluation.status())},
                            {"stability", evaluation.stability.to_json()},
                            {"final_value", evaluation.final_value.to_json()},
                            {"metrics", metrics_json(evaluation.metrics)},
                            {"specs", specs_json(evaluation.verdicts)},
                            {"controller", controller},
                            {"integrator", integrator_json(stats)}};
  // Only for a scenario with events, so that other summaries read as before.
  if (!scenario.events.empty()) add_events_json(summary, scenario, stats);
  // Only for named sensors, likewise.
  for (const SensorSpec& sensor : scenario.sensors)
    summary["sensors"].push_back(sensor_json(sensor));
  // Only for controllers with an execution time, likewise.
  for (const auto& [c, counts] : timed_controllers(scenario, stats)) {
    summary["overruns"].push_back({{"controller", c->name},
                                   {"overrun", overrun_policy_name(c->execution.overrun)},
                                   {"jobs", counts.jobs},
                                   {"overruns", counts.overruns},
                                   {"skipped", counts.skipped},
                                   {"late_starts", counts.late_starts}});
  }
  return summary;
}

namespace {

nlohmann::json time_or_null(std::optional<double> time_s) {
  return time_s ? nlohmann::json(*time_s) : nlohmann::json(nullptr);
}

// A run that did not finish: no metrics, the status and its details under their own key.
nlohmann::json unfinished_summary_json(const Scenario& scenario, const char* status,
                                       const char* key, nlohmann::json details,
                                       const Stability& loop, const nlohmann::json& controller) {
  return {{"cosim_version", kVersion}, {"scenario", scenario.name},   {"status", status},
          {key, std::move(details)},   {"stability", loop.to_json()}, {"metrics", nullptr},
          {"controller", controller}};
}

}  // namespace

nlohmann::json failed_summary_json(const Scenario& scenario, const SimulationError& failure,
                                   const Stability& loop, const nlohmann::json& controller) {
  return unfinished_summary_json(
      scenario, status_name(RunStatus::failed), "failure",
      {{"time_s", time_or_null(failure.time_s())}, {"reason", failure.what()}}, loop, controller);
}

nlohmann::json interrupted_summary_json(const Scenario& scenario, const Interrupted& stop,
                                        const Stability& loop, const nlohmann::json& controller) {
  return unfinished_summary_json(
      scenario, "interrupted", "interrupted",
      {{"time_s", time_or_null(stop.time_s())}, {"signal", signal_name(stop.signal_number())}},
      loop, controller);
}

namespace {

// A metric that does not exist for the run (NaN) prints as "undefined", as JSON says null.
std::string metric_text(double value) {
  if (std::isnan(value)) return "undefined";
  std::ostringstream text;
  text << std::setprecision(6) << value;
  return text.str();
}

}  // namespace

void print_summary(std::ostream& out, const Scenario& scenario, const RunEvaluation& evaluation,
                   const nlohmann::json& controller, const RunStats& stats) {
  out << "scenario    " << scenario.name;
  if (!scenario.description.empty()) out << ": " << scenario.description;
  out << "\n";
  if (!controller.is_null()) print_controller_text(out, controller);
  for (const SensorSpec& sensor : scenario.sensors)
    out << "sensor      " << sensor_text(sensor) << "\n";
  if (scenario.discrete_plant) {
    out << "integrator  none: a discrete plant, run sample by sample; " << stats.controller_ticks
        << " controller ticks\n";
  } else {
    if (stats.solver) {
      out << "solver      " << solver_name(*stats.solver) << " (" << stats.solver->reason << ")\n";
    }
    out << "integrator  " << stats.integrator.steps << " steps, " << stats.integrator.rhs_evals
        << " rhs evaluations, " << stats.integrator.reinits << " reinits, "
        << stats.controller_ticks << " controller ticks\n";
    for (const auto& [c, counts] : timed_controllers(scenario, stats)) {
      out << "timing      " << controller_label(*c)
          << " (overrun: " << overrun_policy_name(c->execution.overrun) << "): " << counts.jobs
          << " jobs, " << counts.overruns << " overran their period, "
          << (c->execution.overrun == OverrunPolicy::skip
                  ? std::to_string(counts.skipped) + " ticks skipped\n"
                  : std::to_string(counts.late_starts) + " started late\n");
    }
    if (stats.integrator.crossings > 0 || stats.mode_changes > 0) {
      out << "events      " << stats.integrator.crossings << " crossings located, "
          << stats.mode_changes << " mode changes in the plant\n";
    }
    for (std::size_t i = 0; i < scenario.events.size(); ++i) {
      const EventSpec& e = scenario.events[i];
      const std::vector<double>& times = stats.events.at(i).times_s;
      out << "event       " << e.name << " (" << e.signal << (e.upward ? " above " : " below ")
          << number_text(e.level) << ", " << action_name(e) << "): " << times.size()
          << (times.size() == 1 ? " crossing" : " crossings");
      for (std::size_t k = 0; k < times.size(); ++k) {
        out << (k == 0 ? " at t = " : ", ") << time_text(times[k]);
      }
      out << (times.empty() ? "\n" : " s\n");
    }
    if (stats.stopped_by) {
      out << "stopped     by event '" << stats.stopped_by->name
          << "' at t = " << time_text(stats.stopped_by->time_s) << " s (duration "
          << time_text(scenario.duration_s) << " s)\n";
    }
  }
  if (const std::string verdict = evaluation.stability.verdict(); !verdict.empty()) {
    out << "stability   " << verdict << "\n";
  }
  // What the rise and settling times and the overshoot were measured against.
  if (evaluation.stability.stable() && is_step(*scenario.setpoint, 0.0, scenario.duration_s)) {
    out << "final value " << evaluation.final_value.text() << "\n";
  }
  out << "metrics    ";
  for (const std::string& name : reported_metric_names(scenario)) {
    out << " " << name << "=" << metric_text(metric_value(evaluation.metrics, name));
  }
  out << "\n";
  for (const SpecVerdict& v : evaluation.verdicts) {
    out << "spec        " << metric_label(v.spec) << (v.spec.is_upper_bound ? " <= " : " >= ")
        << v.spec.bound << ": " << metric_text(v.value) << "  " << (v.pass ? "PASS" : "FAIL")
        << "\n";
  }
}

}  // namespace cosim
