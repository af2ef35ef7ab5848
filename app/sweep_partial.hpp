// The rows of a sweep still running, on disk: sweep.partial.csv gets each run's line the
// moment it finishes (in the order they finish, flushed), beside sweep.partial.json, what
// the sweep is. When the sweep ends they are replaced by sweep.csv and sweep.json; when it
// is killed (a job's time limit, a lost node) they stay, and `cosim sweep --resume` runs
// only the runs they do not hold (docs/sweeps.md).
#pragma once

#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/sweep_json.hpp"
#include "cosim/analysis/sweep.hpp"

namespace cosim {

// What must match for rows to be resumed: the scenario file's bytes, the overrides, the
// shard and the plan (seed, samples, keys...).
nlohmann::json sweep_identity_json(const SweepIdentity& identity, const SweepPlan& plan);

class PartialRows {
 public:
  // Starts sweep.partial.csv (its header, then `resumed` rows) and sweep.partial.json.
  PartialRows(const std::filesystem::path& dir, const nlohmann::json& identity,
              const SweepColumns& columns, const std::vector<SweepRow>& resumed);
  // Thread-safe: appends the row's line and flushes it.
  void append(const SweepRow& row);
  // Once sweep.csv and sweep.json are written: the partial files go.
  void remove();

 private:
  std::filesystem::path csv_, json_;
  std::ofstream out_;
  std::mutex mutex_;
};

// The rows a --resume keeps, and where they came from: sweep.partial.csv when it is there
// (a truncated last line, from a kill mid-write, is dropped), else a finished sweep.csv;
// none when neither is. Throws InputError naming the file when it is another sweep's
// (another scenario file or version of it, other overrides, another shard or plan).
struct ResumedRows {
  std::vector<SweepRow> rows;
  std::filesystem::path source;  // empty when nothing was resumed
};
ResumedRows resumable_rows(const std::filesystem::path& dir, const nlohmann::json& identity,
                           const SweepColumns& columns);

}  // namespace cosim
