#include "cosim/analysis/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cosim/analysis/work_queue.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/stop_request.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ScenarioRun build_run(const std::filesystem::path& scenario_file,
                      const std::vector<std::string>& overrides, const SweepRunPlan& plan,
                      const ResourceLimits& limits) {
  return ScenarioRun(load_scenario(scenario_file, sweep_run_overrides(overrides, plan), limits));
}

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

SweepRow failed_row(const SweepColumns& columns, SweepRow row, const std::string& why) {
  row.status = RunStatus::failed;
  row.metrics.assign(columns.metrics.size(), kNaN);
  row.passes.assign(columns.specs.size(), false);
  row.error = one_line(why);
  return row;
}

}  // namespace

SweepColumns sweep_columns(const Scenario& scenario, const SweepPlan& plan) {
  return {plan.keys(), reported_metric_names(scenario), scenario.specs};
}

std::string spec_label(const SpecCheck& spec) {
  return metric_label(spec) + (spec.is_upper_bound ? " <= " : " >= ") +
         exact_number_text(spec.bound);
}

VariantRun run_sweep_run_in_memory(ScenarioRun& run, const SweepRunPlan&) {
  VariantRun r;
  r.stats = run.run({});
  r.evaluation = evaluate_run(run);
  return r;
}

std::vector<std::string> sweep_run_overrides(const std::vector<std::string>& overrides,
                                             const SweepRunPlan& plan) {
  std::vector<std::string> all = overrides;
  const std::vector<std::string> swept = plan.assignments();
  all.insert(all.end(), swept.begin(), swept.end());
  return all;
}

void check_sweep_runs(const std::filesystem::path& scenario_file,
                      const std::vector<std::string>& overrides, const SweepPlan& plan,
                      const ResourceLimits& limits) {
  for (std::size_t g = 0; g < plan.grid_points(); ++g) {
    const SweepRunPlan run = plan.centre_run(g);
    try {
      build_run(scenario_file, overrides, run, limits);
    } catch (const InputError& e) {
      throw InputError(scenario_file.string() + ": sweep: grid point " + std::to_string(g) + " (" +
                       joined(run.assignments(), " ") + "): " + e.what());
    }
  }
}

SweepRow run_sweep_row(const std::filesystem::path& scenario_file,
                       const std::vector<std::string>& overrides, const SweepRunPlan& plan,
                       const SweepColumns& columns, const SweepRunner& runner,
                       const ResourceLimits& limits) {
  SweepRow row;
  row.index = plan.index;
  for (const SweptValue& v : plan.values) row.values.push_back(v.text);
  VariantRun result;
  try {
    ScenarioRun run = build_run(scenario_file, overrides, plan, limits);
    result = runner(run, plan);
  } catch (const Interrupted&) {
    throw;  // not the run's outcome: the sweep stops, and --resume reruns it
  } catch (const Error& e) {
    // A draw the scenario refuses (a negative inertia) or a simulation that fails.
    return failed_row(columns, std::move(row), e.what());
  }
  row.status = result.evaluation.status();
  for (const std::string& name : columns.metrics) {
    const std::optional<double> v = find_metric(result.evaluation.metrics, name);
    row.metrics.push_back(v && std::isfinite(*v) ? *v : kNaN);
  }
  for (const SpecVerdict& v : result.evaluation.verdicts) row.passes.push_back(v.pass);
  row.passes.resize(columns.specs.size(), false);
  return row;
}

std::vector<SweepRow> run_sweep(const std::filesystem::path& scenario_file,
                                const std::vector<std::string>& overrides, const SweepPlan& plan,
                                const SweepColumns& columns,
                                const std::vector<std::size_t>& indices,
                                const SweepOptions& options) {
  std::vector<SweepRow> rows(indices.size());
  run_work_queue(indices.size(), options.threads, [&](std::size_t i) {
    rows[i] = run_sweep_row(scenario_file, overrides, plan.run(indices[i]), columns, options.runner,
                            options.limits);
    if (options.row_done) options.row_done(rows[i]);
  });
  return rows;
}

}  // namespace cosim
