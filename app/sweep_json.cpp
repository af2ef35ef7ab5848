#include "app/sweep_json.hpp"

#include <cmath>

#include "cosim/version.hpp"

namespace cosim {

namespace {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

nlohmann::json run_value(const RunValue& v) { return {{"value", v.value}, {"run", v.run}}; }

nlohmann::json interval_json(const Interval& i) { return {{"low", i.low}, {"high", i.high}}; }

nlohmann::json rate_json(std::size_t passed, std::size_t runs, const Interval& wilson) {
  if (runs == 0) return {{"passed", 0}, {"runs", 0}, {"rate", nullptr}, {"wilson_95", nullptr}};
  return {{"passed", passed},
          {"runs", runs},
          {"rate", static_cast<double>(passed) / static_cast<double>(runs)},
          {"wilson_95", interval_json(wilson)}};
}

nlohmann::json metrics_json(const std::vector<MetricStatistics>& metrics) {
  nlohmann::json j = nlohmann::json::object();
  for (const MetricStatistics& m : metrics) {
    if (m.defined == 0) {
      j[m.name] = {{"defined", 0}};
      continue;
    }
    j[m.name] = {{"defined", m.defined},
                 {"p5", m.p5},
                 {"p50", m.p50},
                 {"p95", m.p95},
                 {"min", run_value(m.min)},
                 {"max", run_value(m.max)}};
  }
  return j;
}

nlohmann::json specs_json(const std::vector<SpecStatistics>& specs, std::size_t runs) {
  nlohmann::json j = nlohmann::json::array();
  for (const SpecStatistics& s : specs) {
    nlohmann::json spec = rate_json(s.passed, runs, s.wilson);
    spec["spec"] = spec_label(s.spec);
    spec["metric"] = metric_label(s.spec);
    spec[s.spec.is_upper_bound ? "max" : "min"] = s.spec.bound;
    spec["worst"] = s.worst ? run_value(*s.worst) : nullptr;
    j.push_back(spec);
  }
  return j;
}

nlohmann::json sensitivity_json(const std::vector<Sensitivity>& sensitivity) {
  nlohmann::json j = nlohmann::json::object();
  for (const Sensitivity& s : sensitivity) {
    j[s.key][s.metric] = {{"spearman", number_or_null(s.spearman)}, {"runs", s.pairs}};
  }
  return j;
}

nlohmann::json plan_json(const SweepPlan& plan) {
  const SweepSpec& spec = plan.spec();
  return {{"seed", spec.seed},
          {"samples", spec.samples},
          {"grid_points", plan.grid_points()},
          {"runs", plan.run_count()},
          {"keys", plan.keys()},
          {"noise_seed", spec.noise_seed_per_run ? "per_run" : "fixed"},
          {"keep_traces", keep_traces_name(spec.keep_traces)}};
}

}  // namespace

nlohmann::json sweep_json(const SweepIdentity& identity, const SweepPlan& plan,
                          const SweepStatistics& statistics, const std::vector<KeptTrace>& kept) {
  nlohmann::json status = nlohmann::json::object();
  for (const RunStatus s :
       {RunStatus::failed, RunStatus::unstable, RunStatus::spec_failed, RunStatus::ok}) {
    status[status_name(s)] = statistics.status_counts[static_cast<std::size_t>(s)];
  }
  nlohmann::json traces = nlohmann::json::array();
  for (const KeptTrace& k : kept) {
    traces.push_back({{"run", k.run}, {"folder", k.folder}, {"worst_of", k.worst_of}});
  }
  nlohmann::json j{{"cosim_version", kVersion},
                   {"scenario", identity.scenario},
                   {"scenario_file", identity.scenario_file},
                   {"scenario_sha256", identity.scenario_sha256},
                   {"overrides", identity.overrides},
                   {"sweep", plan_json(plan)},
                   {"runs", statistics.runs},
                   {"status_counts", status},
                   {"pass_rate", rate_json(statistics.passed, statistics.runs, statistics.wilson)},
                   {"metrics", metrics_json(statistics.metrics)},
                   {"specs", specs_json(statistics.specs, statistics.runs)},
                   {"sensitivity", sensitivity_json(statistics.sensitivity)},
                   {"kept_traces", traces}};
  if (identity.shard) {
    j["shard"] = {{"index", identity.shard->index}, {"count", identity.shard->count}};
  }
  return j;
}

}  // namespace cosim
