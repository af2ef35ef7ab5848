#include "app/summary.hpp"

#include <cmath>
#include <iomanip>

#include "engine/error.hpp"

namespace cosim {

RunMetrics compute_run_metrics(const Scenario& scenario, std::span<const double> t_s,
                               std::span<const double> r, std::span<const double> y,
                               std::span<const double> u) {
  return {compute_step_metrics(t_s, r, y, u),
          compute_tracking_metrics(t_s, r, y, scenario.setpoint->sinusoid_omega_rad_per_s())};
}

double metric_value(const RunMetrics& metrics, const std::string& name) {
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
  throw Error("unknown metric '" + name + "'");
}

std::vector<SpecVerdict> check_specs(const std::vector<SpecCheck>& specs, const RunMetrics& m) {
  std::vector<SpecVerdict> verdicts;
  for (const SpecCheck& spec : specs) {
    const double value = metric_value(m, spec.metric);
    // A metric that does not exist (never settled) fails any bound on it.
    const bool pass = spec.is_upper_bound ? value <= spec.bound : value >= spec.bound;
    verdicts.push_back({spec, value, pass});
  }
  return verdicts;
}

nlohmann::json summary_json(const Scenario& scenario, const RunMetrics& metrics,
                            const std::vector<SpecVerdict>& verdicts,
                            const nlohmann::json& controller, const RunStats& stats) {
  nlohmann::json metric_map = nlohmann::json::object();
  for (const std::string& name : spec_metric_names()) {
    const double v = metric_value(metrics, name);
    metric_map[name] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  }
  nlohmann::json specs = nlohmann::json::array();
  for (const SpecVerdict& v : verdicts) {
    specs.push_back({{"metric", v.spec.metric},
                     {v.spec.is_upper_bound ? "max" : "min", v.spec.bound},
                     {"value", std::isfinite(v.value) ? nlohmann::json(v.value) : nullptr},
                     {"pass", v.pass}});
  }
  return {{"scenario", scenario.name},
          {"metrics", metric_map},
          {"specs", specs},
          {"controller", controller},
          {"integrator",
           {{"steps", stats.integrator.steps},
            {"rhs_evals", stats.integrator.rhs_evals},
            {"reinits", stats.integrator.reinits}}}};
}

void print_summary(std::ostream& out, const Scenario& scenario, const RunMetrics& metrics,
                   const std::vector<SpecVerdict>& verdicts, const nlohmann::json& controller,
                   const RunStats& stats) {
  out << "scenario    " << scenario.name;
  if (!scenario.description.empty()) out << ": " << scenario.description;
  out << "\n";
  if (!controller.is_null()) out << "controller  " << controller.dump() << "\n";
  out << "integrator  " << stats.integrator.steps << " steps, " << stats.integrator.rhs_evals
      << " rhs evaluations, " << stats.integrator.reinits << " reinits, " << stats.controller_ticks
      << " controller ticks\n";
  out << "metrics    ";
  for (const std::string& name : spec_metric_names()) {
    out << " " << name << "=" << std::setprecision(6) << metric_value(metrics, name);
  }
  out << "\n";
  for (const SpecVerdict& v : verdicts) {
    out << "spec        " << v.spec.metric << (v.spec.is_upper_bound ? " <= " : " >= ")
        << v.spec.bound << ": " << std::setprecision(6) << v.value << "  "
        << (v.pass ? "PASS" : "FAIL") << "\n";
  }
}

}  // namespace cosim
