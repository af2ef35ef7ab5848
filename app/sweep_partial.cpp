#include "app/sweep_partial.hpp"

#include <set>

#include "app/csv_fields.hpp"
#include "app/plot_data.hpp"
#include "app/sweep_table.hpp"
#include "cosim/core/error.hpp"
#include "cosim/engine/atomic_file.hpp"

namespace cosim {

namespace {

constexpr const char* kPartialCsv = "sweep.partial.csv";
constexpr const char* kPartialJson = "sweep.partial.json";

std::string header_line(const SweepColumns& columns) {
  std::string line;
  for (const std::string& name : sweep_csv_header(columns)) {
    line += (line.empty() ? "" : ",") + csv_field(name);
  }
  return line;
}

void require_same_sweep(const nlohmann::json& written, const nlohmann::json& identity,
                        const std::filesystem::path& file) {
  if (written != identity) {
    throw InputError(file.string() +
                     ": another sweep's results (the scenario file, its contents, the "
                     "overrides, the shard or the sweep section differ): run without --resume "
                     "to start again");
  }
}

// The rows of a partial file; a line that cannot be read is only allowed last (cut short).
std::vector<SweepRow> partial_rows(const std::filesystem::path& file, const SweepColumns& columns) {
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line) || line != header_line(columns)) {
    throw InputError(file.string() + ":1: the columns are not this sweep's");
  }
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  std::vector<SweepRow> rows;
  std::set<std::size_t> seen;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string where = file.string() + ":" + std::to_string(i + 2);
    try {
      SweepRow row = parse_sweep_csv_line(lines[i], columns, where);
      if (seen.insert(row.index).second) rows.push_back(std::move(row));
    } catch (const InputError&) {
      if (i + 1 < lines.size()) throw;  // only the last line may be cut short by a kill
    }
  }
  return rows;
}

}  // namespace

nlohmann::json sweep_identity_json(const SweepIdentity& identity, const SweepPlan& plan) {
  nlohmann::json j = sweep_json(identity, plan, SweepStatistics{}, {});
  nlohmann::json id;
  for (const char* key :
       {"scenario", "scenario_file", "scenario_sha256", "overrides", "sweep", "cosim_version"}) {
    id[key] = j.at(key);
  }
  id["shard"] = j.contains("shard") ? j.at("shard") : nullptr;
  return id;
}

PartialRows::PartialRows(const std::filesystem::path& dir, const nlohmann::json& identity,
                         const SweepColumns& columns, const std::vector<SweepRow>& resumed)
    : csv_(dir / kPartialCsv), json_(dir / kPartialJson) {
  AtomicFile json(json_);
  json.stream() << identity.dump(2) << "\n";
  json.commit();
  // The resumed rows written again: the new file holds every finished row.
  AtomicFile csv(csv_);
  csv.stream() << header_line(columns) << "\n";
  for (const SweepRow& row : resumed) csv.stream() << sweep_csv_line(row) << "\n";
  csv.commit();
  out_.open(csv_, std::ios::app);
  if (!out_) throw InputError(csv_.string() + ": cannot write the sweep's rows");
}

void PartialRows::append(const SweepRow& row) {
  const std::lock_guard<std::mutex> lock(mutex_);
  out_ << sweep_csv_line(row) << "\n" << std::flush;
}

void PartialRows::remove() {
  out_.close();
  std::filesystem::remove(csv_);
  std::filesystem::remove(json_);
}

ResumedRows resumable_rows(const std::filesystem::path& dir, const nlohmann::json& identity,
                           const SweepColumns& columns) {
  if (std::filesystem::exists(dir / kPartialCsv)) {
    require_same_sweep(read_json_file(dir / kPartialJson), identity, dir / kPartialJson);
    return {partial_rows(dir / kPartialCsv, columns), dir / kPartialCsv};
  }
  if (std::filesystem::exists(dir / "sweep.csv")) {
    const nlohmann::json written = read_json_file(dir / "sweep.json");
    nlohmann::json id;
    for (const auto& [key, value] : identity.items()) {
      id[key] =
          key == "shard" && !written.contains("shard") ? nullptr : written.value(key, nullptr);
    }
    require_same_sweep(id, identity, dir / "sweep.json");
    return {read_sweep_csv(dir / "sweep.csv", columns), dir / "sweep.csv"};
  }
  return {};
}

}  // namespace cosim
