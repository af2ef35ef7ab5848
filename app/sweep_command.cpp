#include "app/sweep_command.hpp"

#include <algorithm>
#include <charconv>
#include <iostream>
#include <mutex>
#include <set>

#include "app/plot_command.hpp"
#include "app/progress.hpp"
#include "app/provenance.hpp"
#include "app/results_folder.hpp"
#include "app/run_output.hpp"
#include "app/sweep_partial.hpp"
#include "app/sweep_results.hpp"
#include "app/sweep_table.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/stop_request.hpp"

namespace cosim {

namespace {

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

// keep_traces: all: every run that wrote its files (not one the scenario refused).
std::vector<KeptTrace> all_kept(const std::filesystem::path& dir, const std::vector<SweepRow>& rows,
                                std::size_t run_count) {
  std::vector<KeptTrace> kept;
  for (const SweepRow& row : rows) {
    const std::string folder = trace_folder(row.index, run_count);
    if (std::filesystem::exists(dir / folder)) kept.push_back({row.index, folder, {}});
  }
  return kept;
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
  const LoadedSweep sweep = load_sweep(run.scenario_file, run.overrides, run.limits);
  // The runs are valid before anything is written: no half-written folder.
  check_sweep_runs(run.scenario_file, run.overrides, sweep.plan, run.limits);
  const std::filesystem::path dir =
      run.out_dir.value_or(std::filesystem::path("results") / sweep.scenario.name);
  const bool writer = !request.ranks || request.ranks->writes_results();
  const KeepTraces keep = sweep.plan.spec().keep_traces;
  const SweepIdentity identity{sweep.scenario.name,
                               std::filesystem::absolute(run.scenario_file).lexically_normal(),
                               file_sha256(run.scenario_file), run.overrides, request.shard};
  const nlohmann::json identity_json = sweep_identity_json(identity, sweep.plan);
  ResumedRows resumed;
  std::optional<PartialRows> partial;
  if (writer) {
    try {
      create_output_folder(dir);
      if (request.resume) resumed = resumable_rows(dir, identity_json, sweep.columns);
      // Resumed traces of keep_traces: all are the resumed runs'; the rest is redone.
      if (!request.resume || keep != KeepTraces::all) {
        remove_previous_results(dir, ResultsOf::sweep);
      }
      partial.emplace(dir, identity_json, sweep.columns, resumed.rows);
    } catch (const InputError& e) {
      if (!request.ranks) throw;
      std::cerr << "cosim: error: " << e.what() << "\n";
      request.ranks->abort(kExitBadInput);  // the other ranks wait for runs: end them too
    }
  }

  const std::vector<std::size_t> indices = shard_indices(sweep.plan.run_count(), request.shard);
  std::set<std::size_t> done;
  for (const SweepRow& row : resumed.rows) done.insert(row.index);
  std::vector<std::size_t> to_run;
  for (const std::size_t k : indices) {
    if (!done.count(k)) to_run.push_back(k);
  }
  Progress progress("sweep runs", to_run.size(), writer ? progress_terminal : nullptr);
  const SweepRunner runner = keep == KeepTraces::all
                                 ? writing_traces(dir, run, sweep.plan.run_count())
                                 : SweepRunner(run_sweep_run_in_memory);
  std::vector<SweepRow> rows = resumed.rows;
  const auto row_done = [&](SweepRow row) {
    partial->append(row);
    progress.item_done(row.status == RunStatus::failed);
    rows.push_back(std::move(row));
  };
  if (request.ranks) {
    // Each rank runs its runs to their sweep.csv lines; rank 0 reads them back.
    request.ranks->run(
        to_run,
        [&](std::size_t k) {
          return sweep_csv_line(run_sweep_row(run.scenario_file, run.overrides, sweep.plan.run(k),
                                              sweep.columns, runner, run.limits));
        },
        [&](std::size_t k, const std::string& line) {
          row_done(parse_sweep_csv_line(line, sweep.columns, "run " + std::to_string(k)));
        });
    if (!writer) return 0;
  } else {
    std::mutex rows_mutex;  // row_done runs on the worker that finished the run
    SweepOptions options;
    options.threads = request.threads;
    options.runner = runner;
    options.limits = run.limits;
    options.row_done = [&](const SweepRow& row) {
      const std::lock_guard<std::mutex> lock(rows_mutex);
      row_done(row);
    };
    try {
      run_sweep(run.scenario_file, run.overrides, sweep.plan, sweep.columns, to_run, options);
    } catch (const Interrupted&) {
      // The workers have stopped: `rows` holds every run that finished, all in the partial file.
      out << "kept        " << rows.size() << " of " << indices.size() << " runs in "
          << (dir / "sweep.partial.csv").string() << "; `cosim sweep " << run.scenario_file.string()
          << " --out " << dir.string() << " --resume` (with the same --set) runs the other "
          << indices.size() - rows.size() << "\n";
      throw;
    }
  }

  // In run order from here on: the rows came in the order the runs finished.
  std::sort(rows.begin(), rows.end(),
            [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
  const SweepStatistics statistics = sweep_statistics(sweep.columns, sweep.numeric, rows);
  std::vector<KeptTrace> kept;
  if (keep == KeepTraces::all) kept = all_kept(dir, rows, sweep.plan.run_count());
  if (keep == KeepTraces::worst) kept = rerun_worst(dir, run, sweep, statistics);
  const SweepFiles files = write_sweep_files(dir, identity, sweep, rows, statistics, kept);
  partial->remove();

  if (!resumed.source.empty()) {
    out << "resumed     " << resumed.rows.size() << " runs from " << resumed.source.string()
        << "; ran the other " << to_run.size() << "\n";
  }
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
  if (run.plot && can_draw_figures("figures")) plot_sweep(dir, out);
  return 0;
}

}  // namespace cosim
