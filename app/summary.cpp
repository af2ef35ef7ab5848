#include "app/summary.hpp"

#include <cmath>
#include <iomanip>

#include "cosim/version.hpp"

namespace cosim {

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
    specs.push_back(spec);
  }
  return specs;
}

nlohmann::json integrator_json(const RunStats& stats) {
  return {{"steps", stats.integrator.steps},
          {"rhs_evals", stats.integrator.rhs_evals},
          {"reinits", stats.integrator.reinits}};
}

nlohmann::json summary_json(const Scenario& scenario, const RunMetrics& metrics,
                            const std::vector<SpecVerdict>& verdicts,
                            const nlohmann::json& controller, const RunStats& stats) {
  return {{"cosim_version", kVersion},        {"scenario", scenario.name},
          {"metrics", metrics_json(metrics)}, {"specs", specs_json(verdicts)},
          {"controller", controller},         {"integrator", integrator_json(stats)}};
}

void print_summary(std::ostream& out, const Scenario& scenario, const RunMetrics& metrics,
                   const std::vector<SpecVerdict>& verdicts, const nlohmann::json& controller,
                   const RunStats& stats) {
  out << "scenario    " << scenario.name;
  if (!scenario.description.empty()) out << ": " << scenario.description;
  out << "\n";
  if (!controller.is_null()) out << "controller  " << controller.dump() << "\n";
  if (scenario.discrete_plant) {
    out << "integrator  none: a discrete plant, run sample by sample; " << stats.controller_ticks
        << " controller ticks\n";
  } else {
    out << "integrator  " << stats.integrator.steps << " steps, " << stats.integrator.rhs_evals
        << " rhs evaluations, " << stats.integrator.reinits << " reinits, "
        << stats.controller_ticks << " controller ticks\n";
  }
  out << "metrics    ";
  for (const std::string& name : reported_metric_names(scenario)) {
    out << " " << name << "=" << std::setprecision(6) << metric_value(metrics, name);
  }
  out << "\n";
  for (const SpecVerdict& v : verdicts) {
    out << "spec        " << metric_label(v.spec) << (v.spec.is_upper_bound ? " <= " : " >= ")
        << v.spec.bound << ": " << std::setprecision(6) << v.value << "  "
        << (v.pass ? "PASS" : "FAIL") << "\n";
  }
}

}  // namespace cosim
