// What `cosim sweep` and `cosim sweep-merge` share: the sweep as the file and the command
// line define it, the runs of a shard, the kept traces' folders, sweep.csv and sweep.json
// written from the rows, and the lines printed about them.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/sweep_json.hpp"
#include "cosim/analysis/sweep.hpp"
#include "cosim/analysis/sweep_statistics.hpp"
#include "cosim/assembly/scenario.hpp"

namespace cosim {

// A sweep as the command line and the file define it.
struct LoadedSweep {
  Scenario scenario;
  SweepPlan plan;
  SweepColumns columns;
  std::vector<bool> numeric;  // per key of columns.keys: a numeric factor
};

// Throws InputError when the scenario has no sweep: section.
LoadedSweep load_sweep(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                       const ResourceLimits& limits = ResourceLimits());

// The runs of a shard (index % count == index - 1), or every run.
std::vector<std::size_t> shard_indices(std::size_t run_count, const std::optional<Shard>& shard);

// "traces/run_007" for run 7 of a sweep of up to 1000 runs: names that sort by run.
std::string trace_folder(std::size_t run, std::size_t run_count);

// Each spec's worst run, with the labels of the specs it is the worst of.
std::map<std::size_t, std::vector<std::string>> worst_runs(const SweepStatistics& statistics);

// keep_traces: worst: each spec's worst run run again, now writing its files under dir.
std::vector<KeptTrace> rerun_worst(const std::filesystem::path& dir, const RunRequest& request,
                                   const LoadedSweep& sweep, const SweepStatistics& statistics);

struct SweepFiles {
  std::filesystem::path csv, json;
};

// Writes sweep.csv (the rows by index) and sweep.json, each complete or not at all.
SweepFiles write_sweep_files(const std::filesystem::path& dir, const SweepIdentity& identity,
                             const LoadedSweep& sweep, std::vector<SweepRow> rows,
                             const SweepStatistics& statistics, const std::vector<KeptTrace>& kept);

// The status counts, the pass rate with its interval, and each spec's line.
void print_statistics(std::ostream& out, const SweepStatistics& statistics);

}  // namespace cosim
