// sweep.json (docs/output-files.md): what the sweep was (scenario, overrides, seed, keys)
// and its statistics. Nothing in it depends on the machine, the time or the number of
// workers, so that the same sweep gives the same bytes however it ran, and a merge of its
// shards gives those bytes too.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cosim/analysis/sweep_statistics.hpp"
#include "cosim/assembly/sweep_plan.hpp"

namespace cosim {

// Which of N shards a folder holds: runs with index % count == index - 1.
struct Shard {
  std::size_t index = 1;  // 1..count
  std::size_t count = 1;
};

// What identifies a sweep across its shards.
struct SweepIdentity {
  std::string scenario;       // its name
  std::string scenario_file;  // absolute
  std::string scenario_sha256;
  std::vector<std::string> overrides;
  std::optional<Shard> shard;
};

// A trace kept (keep_traces): the run, its folder under the results folder, and the
// specs it is the worst run of (empty for keep_traces: all).
struct KeptTrace {
  std::size_t run = 0;
  std::string folder;  // "traces/run_0017"
  std::vector<std::string> worst_of;
};

nlohmann::json sweep_json(const SweepIdentity& identity, const SweepPlan& plan,
                          const SweepStatistics& statistics, const std::vector<KeptTrace>& kept);

}  // namespace cosim
