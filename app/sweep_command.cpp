#include "app/sweep_command.hpp"

#include <algorithm>
#include <charconv>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "app/plot_data.hpp"
#include "app/progress.hpp"
#include "app/provenance.hpp"
#include "app/results_folder.hpp"
#include "app/run_output.hpp"
#include "app/sweep_table.hpp"
#include "cosim/analysis/sweep.hpp"
#include "cosim/analysis/sweep_statistics.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/engine/atomic_file.hpp"

namespace cosim {

namespace {

// A sweep as the command line and the file define it.
struct LoadedSweep {
  Scenario scenario;
  SweepPlan plan;
  SweepColumns columns;
  std::vector<bool> numeric;  // per key of columns.keys
};

LoadedSweep load_sweep(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides) {
  Scenario scenario = load_scenario(file, overrides);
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

// keep_traces: all: each run writes its files as it runs.
SweepRunner writing_traces(const std::filesystem::path& dir, const RunRequest& request,
                           std::size_t run_count) {
  return [dir, request, run_count](ScenarioRun& run, const SweepRunPlan& plan) {
    const std::filesystem::path folder = dir / trace_folder(plan.index, run_count);
    create_output_folder(folder);
    const RunOutcome outcome =
        run_and_write(run, folder, sweep_run_overrides(request.overrides, plan), request.mat);
    return VariantRun{outcome.stats, static_cast<const RunEvaluation&>(outcome)};
  };
}

// keep_traces: worst: the worst run of each spec run again, now writing its files (a run
// is reproducible: the same overrides give the same run).
std::vector<KeptTrace> rerun_worst(const std::filesystem::path& dir, const RunRequest& request,
                                   const LoadedSweep& sweep, const SweepStatistics& statistics) {
  std::map<std::size_t, std::vector<std::string>> worst_of;
  for (const SpecStatistics& s : statistics.specs) {
    if (s.worst) worst_of[s.worst->run].push_back(spec_label(s.spec));
  }
  std::vector<KeptTrace> kept;
  for (const auto& [run_index, specs] : worst_of) {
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

std::vector<KeptTrace> all_kept(const std::vector<SweepRow>& rows, std::size_t run_count) {
  std::vector<KeptTrace> kept;
  for (const SweepRow& row : rows)
    kept.push_back({row.index, trace_folder(row.index, run_count), {}});
  return kept;
}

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

struct SweepFiles {
  std::filesystem::path csv, json;
};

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

std::vector<std::size_t> shard_indices(std::size_t run_count, const std::optional<Shard>& shard) {
  std::vector<std::size_t> indices;
  for (std::size_t k = 0; k < run_count; ++k) {
    if (!shard || k % shard->count == shard->index - 1) indices.push_back(k);
  }
  return indices;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard shard;
  const auto whole = [](const std::string& part, std::size_t& v) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    return !part.empty() && ec == std::errc() && end == part.data() + part.size();
  };
  if (slash == std::string::npos || !whole(text.substr(0, slash), shard.index) ||
      !whole(text.substr(slash + 1), shard.count) || shard.index < 1 || shard.index > shard.count) {
    throw InputError("--shard " + text + ": expected I/N with 1 <= I <= N (e.g. 2/8)");
  }
  return shard;
}

int sweep_command(const SweepRequest& request, std::ostream& out, std::ostream* progress_terminal) {
  const RunRequest& run = request.run;
  const LoadedSweep sweep = load_sweep(run.scenario_file, run.overrides);
  // The runs are valid before anything is written: no half-written folder.
  check_sweep_runs(run.scenario_file, run.overrides, sweep.plan);
  const std::filesystem::path dir =
      run.out_dir.value_or(std::filesystem::path("results") / sweep.scenario.name);
  create_output_folder(dir);
  remove_previous_results(dir, ResultsOf::sweep);

  const std::vector<std::size_t> indices = shard_indices(sweep.plan.run_count(), request.shard);
  const KeepTraces keep = sweep.plan.spec().keep_traces;
  Progress progress("sweep runs", indices.size(), progress_terminal);
  SweepOptions options;
  options.threads = request.threads;
  if (keep == KeepTraces::all) options.runner = writing_traces(dir, run, sweep.plan.run_count());
  options.row_done = [&](const SweepRow& row) {
    progress.item_done(row.status == RunStatus::failed);
  };
  const std::vector<SweepRow> rows =
      run_sweep(run.scenario_file, run.overrides, sweep.plan, sweep.columns, indices, options);

  const SweepStatistics statistics = sweep_statistics(sweep.columns, sweep.numeric, rows);
  std::vector<KeptTrace> kept;
  if (keep == KeepTraces::all) kept = all_kept(rows, sweep.plan.run_count());
  if (keep == KeepTraces::worst) kept = rerun_worst(dir, run, sweep, statistics);
  const SweepIdentity identity{sweep.scenario.name,
                               std::filesystem::absolute(run.scenario_file).lexically_normal(),
                               file_sha256(run.scenario_file), run.overrides, request.shard};
  const SweepFiles files = write_sweep_files(dir, identity, sweep, rows, statistics, kept);

  out << "scenario    " << sweep.scenario.name << ": " << indices.size() << " runs";
  if (request.shard) {
    out << " (shard " << request.shard->index << "/" << request.shard->count << " of "
        << sweep.plan.run_count() << ")";
  }
  out << ", " << sweep.plan.grid_points() << " grid points x " << sweep.plan.spec().samples
      << " samples\n";
  print_statistics(out, statistics);
  out << "wrote       " << files.csv.string() << ", " << files.json.string();
  if (!kept.empty())
    out << ", " << kept.size() << " traces under " << (dir / "traces").string() << "/";
  out << "\n";
  return 0;
}

int sweep_merge_command(const std::vector<std::filesystem::path>& shard_dirs,
                        const std::filesystem::path& out_dir, std::ostream& out) {
  if (shard_dirs.empty()) throw InputError("sweep-merge: no shard folders given");
  std::optional<SweepIdentity> identity;
  std::optional<LoadedSweep> sweep;
  std::set<std::size_t> shards_seen;
  std::vector<SweepRow> rows;
  std::vector<std::pair<std::filesystem::path, KeptTrace>> kept_found;
  std::size_t shard_count = 0;
  for (const std::filesystem::path& dir : shard_dirs) {
    const std::filesystem::path json_file = dir / "sweep.json";
    const nlohmann::json j = read_json_file(json_file);
    const auto where = json_file.string();
    if (!j.contains("shard")) throw InputError(where + ": not a shard's sweep.json (no shard)");
    const Shard shard{j.at("shard").at("index").get<std::size_t>(),
                      j.at("shard").at("count").get<std::size_t>()};
    const SweepIdentity id{j.at("scenario").get<std::string>(),
                           j.at("scenario_file").get<std::string>(),
                           j.at("scenario_sha256").get<std::string>(),
                           j.at("overrides").get<std::vector<std::string>>(), std::nullopt};
    if (!identity) {
      identity = id;
      shard_count = shard.count;
      if (file_sha256(id.scenario_file) != id.scenario_sha256) {
        throw InputError(where + ": " + id.scenario_file +
                         " has changed since the shards ran (its SHA-256 differs)");
      }
      sweep = load_sweep(id.scenario_file, id.overrides);
    } else if (id.scenario_file != identity->scenario_file ||
               id.scenario_sha256 != identity->scenario_sha256 ||
               id.overrides != identity->overrides || shard.count != shard_count) {
      throw InputError(where +
                       ": another sweep's shard (scenario file, its SHA-256, the "
                       "overrides or the shard count differ from " +
                       shard_dirs.front().string() + "'s)");
    }
    if (!shards_seen.insert(shard.index).second) {
      throw InputError(where + ": shard " + std::to_string(shard.index) + " given twice");
    }
    std::vector<SweepRow> shard_rows = read_sweep_csv(dir / "sweep.csv", sweep->columns);
    const std::vector<std::size_t> expected = shard_indices(sweep->plan.run_count(), shard);
    for (std::size_t i = 0; i < shard_rows.size(); ++i) {
      if (i >= expected.size() || shard_rows[i].index != expected[i]) {
        throw InputError((dir / "sweep.csv").string() + ": the runs are not shard " +
                         std::to_string(shard.index) + "/" + std::to_string(shard.count) + "'s");
      }
    }
    if (shard_rows.size() != expected.size()) {
      throw InputError((dir / "sweep.csv").string() + ": " + std::to_string(shard_rows.size()) +
                       " of the shard's " + std::to_string(expected.size()) + " runs");
    }
    rows.insert(rows.end(), std::make_move_iterator(shard_rows.begin()),
                std::make_move_iterator(shard_rows.end()));
    for (const auto& k : j.at("kept_traces")) {
      kept_found.push_back(
          {dir, {k.at("run").get<std::size_t>(), k.at("folder").get<std::string>(), {}}});
    }
  }
  if (shards_seen.size() != shard_count) {
    throw InputError("sweep-merge: " + std::to_string(shards_seen.size()) + " of " +
                     std::to_string(shard_count) + " shards given");
  }
  const SweepStatistics statistics = sweep_statistics(sweep->columns, sweep->numeric, rows);
  create_output_folder(out_dir);
  remove_previous_results(out_dir, ResultsOf::sweep);
  // The kept traces the whole sweep has: every one (all), or each spec's worst, which is
  // the worst of some shard's and kept there.
  std::vector<KeptTrace> kept;
  const KeepTraces keep = sweep->plan.spec().keep_traces;
  std::map<std::size_t, std::vector<std::string>> worst_of;
  for (const SpecStatistics& s : statistics.specs) {
    if (s.worst) worst_of[s.worst->run].push_back(spec_label(s.spec));
  }
  std::sort(kept_found.begin(), kept_found.end(),
            [](const auto& a, const auto& b) { return a.second.run < b.second.run; });
  for (const auto& [dir, trace] : kept_found) {
    const auto worst = worst_of.find(trace.run);
    if (keep == KeepTraces::worst && worst == worst_of.end()) continue;
    std::filesystem::create_directories(out_dir / trace.folder);
    std::filesystem::copy(dir / trace.folder, out_dir / trace.folder,
                          std::filesystem::copy_options::overwrite_existing |
                              std::filesystem::copy_options::recursive);
    kept.push_back({trace.run, trace.folder,
                    keep == KeepTraces::worst ? worst->second : std::vector<std::string>{}});
  }
  const SweepFiles files = write_sweep_files(out_dir, *identity, *sweep, rows, statistics, kept);
  out << "scenario    " << identity->scenario << ": " << rows.size() << " runs merged from "
      << shard_count << " shards\n";
  print_statistics(out, statistics);
  out << "wrote       " << files.csv.string() << ", " << files.json.string() << "\n";
  return 0;
}

}  // namespace cosim
