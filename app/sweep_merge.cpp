#include <algorithm>
#include <set>

#include "app/plot_data.hpp"
#include "app/provenance.hpp"
#include "app/results_folder.hpp"
#include "app/run_output.hpp"
#include "app/sweep_command.hpp"
#include "app/sweep_results.hpp"
#include "app/sweep_table.hpp"
#include "cosim/core/error.hpp"

namespace cosim {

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
  const std::map<std::size_t, std::vector<std::string>> worst_of = worst_runs(statistics);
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
