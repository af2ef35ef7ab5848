#include "app/sweep_results.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "app/run_output.hpp"
#include "app/sweep_table.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/engine/atomic_file.hpp"

namespace cosim {

namespace {

std::string percent(double fraction) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 100.0 * fraction << " %";
  return s.str();
}

// The key most strongly rank-correlated with the metric, as "rotor.J +0.93".
std::string strongest_key(const SweepStatistics& statistics, const std::string& metric) {
  const Sensitivity* best = nullptr;
  for (const Sensitivity& s : statistics.sensitivity) {
    if (s.metric != metric || std::isnan(s.spearman)) continue;
    if (!best || std::abs(s.spearman) > std::abs(best->spearman)) best = &s;
  }
  if (!best) return "";
  std::ostringstream text;
  text << std::showpos << std::fixed << std::setprecision(2) << best->spearman;
  return ", most sensitive to " + best->key + " (Spearman " + text.str() + ")";
}

}  // namespace

LoadedSweep load_sweep(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                       const ResourceLimits& limits) {
  Scenario scenario = load_scenario(file, overrides, limits);
  if (!scenario.sweep) {
    throw InputError(scenario.file + ": sweep: the scenario has no sweep section to run");
  }
  SweepPlan plan(*scenario.sweep);
  SweepColumns columns = sweep_columns(scenario, plan);
  std::vector<bool> numeric;
  for (const std::string& key : columns.keys) numeric.push_back(plan.is_numeric_factor(key));
  return {std::move(scenario), std::move(plan), std::move(columns), std::move(numeric)};
}

// "traces/run_007" for run 7 of a sweep of up to 1000 runs: names that sort by run.
std::string trace_folder(std::size_t run, std::size_t run_count) {
  const std::size_t width = std::to_string(std::max<std::size_t>(run_count, 2) - 1).size();
  std::string number = std::to_string(run);
  number.insert(0, width - std::min(width, number.size()), '0');
  return "traces/run_" + number;
}

std::vector<std::size_t> shard_indices(std::size_t run_count, const std::optional<Shard>& shard) {
  std::vector<std::size_t> indices;
  for (std::size_t k = 0; k < run_count; ++k) {
    if (!shard || k % shard->count == shard->index - 1) indices.push_back(k);
  }
  return indices;
}

std::map<std::size_t, std::vector<std::string>> worst_runs(const SweepStatistics& statistics) {
  std::map<std::size_t, std::vector<std::string>> worst_of;
  for (const SpecStatistics& s : statistics.specs) {
    if (s.worst) worst_of[s.worst->run].push_back(spec_label(s.spec));
  }
  return worst_of;
}

// A run is reproducible: the same overrides give the same run, now writing its files.
std::vector<KeptTrace> rerun_worst(const std::filesystem::path& dir, const RunRequest& request,
                                   const LoadedSweep& sweep, const SweepStatistics& statistics) {
  std::vector<KeptTrace> kept;
  for (const auto& [run_index, specs] : worst_runs(statistics)) {
    const SweepRunPlan plan = sweep.plan.run(run_index);
    const std::vector<std::string> overrides = sweep_run_overrides(request.overrides, plan);
    const std::string folder = trace_folder(run_index, sweep.plan.run_count());
    create_output_folder(dir / folder);
    ScenarioRun run(load_scenario(request.scenario_file, overrides));
    try {
      run_and_write(run, dir / folder, overrides, request.mat);
    } catch (const SimulationError&) {
      // Its trace up to the failure and its summary are written, as for `cosim run`.
    }
    kept.push_back({run_index, folder, specs});
  }
  return kept;
}

void print_statistics(std::ostream& out, const SweepStatistics& statistics) {
  const auto count = [&](RunStatus s) {
    return std::to_string(statistics.status_counts[static_cast<std::size_t>(s)]);
  };
  out << "status      ok " << count(RunStatus::ok) << ", spec_failed "
      << count(RunStatus::spec_failed) << ", unstable " << count(RunStatus::unstable) << ", failed "
      << count(RunStatus::failed) << "\n";
  if (statistics.runs > 0) {
    out << "pass rate   " << statistics.passed << "/" << statistics.runs << " = "
        << percent(static_cast<double>(statistics.passed) / static_cast<double>(statistics.runs))
        << " (95 % Wilson interval " << percent(statistics.wilson.low) << " to "
        << percent(statistics.wilson.high) << ")\n";
  }
  for (const SpecStatistics& s : statistics.specs) {
    out << "spec        " << spec_label(s.spec) << ": " << s.passed << "/" << statistics.runs
        << " pass";
    if (s.worst) {
      out << ", worst " << number_text(s.worst->value) << " (run " << s.worst->run << ")"
          << strongest_key(statistics, metric_label(s.spec));
    } else {
      out << ", no run where it exists";
    }
    out << "\n";
  }
}

// Writes sweep.csv (rows by index) and sweep.json, each complete or not at all.
SweepFiles write_sweep_files(const std::filesystem::path& dir, const SweepIdentity& identity,
                             const LoadedSweep& sweep, std::vector<SweepRow> rows,
                             const SweepStatistics& statistics,
                             const std::vector<KeptTrace>& kept) {
  std::sort(rows.begin(), rows.end(),
            [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
  const SweepFiles files{dir / "sweep.csv", dir / "sweep.json"};
  AtomicFile csv(files.csv);
  csv.stream() << sweep_csv(sweep.columns, rows);
  AtomicFile json(files.json);
  json.stream() << sweep_json(identity, sweep.plan, statistics, kept).dump(2) << "\n";
  csv.commit();
  json.commit();
  return files;
}

}  // namespace cosim
