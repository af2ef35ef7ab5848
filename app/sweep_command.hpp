// `cosim sweep FILE` and `cosim sweep-merge DIR...` (docs/sweeps.md): every run of the
// scenario's sweep: section (or one shard of them) on the machine's cores, written as
// sweep.csv and sweep.json; and shards' folders merged into the files one sweep gives.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/sweep_json.hpp"
#include "app/sweep_ranks.hpp"

namespace cosim {

struct SweepRequest {
  RunRequest run;        // scenario file, --out, --set
  unsigned threads = 0;  // 0: one per core
  std::optional<Shard> shard;
  bool resume = false;  // keep the rows already in the folder, run only the others
  // The MPI job's ranks to deal the runs to (then `threads` does not apply); null: this
  // process's threads.
  SweepRanks* ranks = nullptr;
};

// "I/N" with 1 <= I <= N; throws InputError naming the option otherwise.
Shard parse_shard(const std::string& text);

// 0 when the sweep ran, whatever its pass rate (failed runs are rows); 2 for bad input.
// Under MPI every rank calls it; only rank 0 writes and prints.
int sweep_command(const SweepRequest& request, std::ostream& out,
                  std::ostream* progress_terminal = nullptr);

// Reads every shard folder (sweep.json, sweep.csv, kept traces), checks they are the
// shards 1..N of one sweep of an unchanged scenario file, and writes into out_dir the
// sweep.csv and sweep.json the whole sweep gives, with the kept traces copied.
int sweep_merge_command(const std::vector<std::filesystem::path>& shard_dirs,
                        const std::filesystem::path& out_dir, std::ostream& out);

}  // namespace cosim
