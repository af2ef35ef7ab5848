// Where a run's results came from, for summary.json's `provenance` block: the scenario
// file (its absolute path and the SHA-256 of its bytes), the --set overrides in the order
// they applied, when the run started and how long it took (docs/output-files.md).
#pragma once

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cosim {

// The moment a run starts: the calendar time it reports, and a steady clock for its
// duration, which a change of the system clock during the run does not skew.
struct RunStart {
  std::chrono::system_clock::time_point utc = std::chrono::system_clock::now();
  std::chrono::steady_clock::time_point steady = std::chrono::steady_clock::now();
};

// {scenario_file, scenario_sha256, overrides, started_utc ("2026-12-16T17:56:03Z"),
// wall_time_s: from `start` to now}. Throws InputError when the file cannot be read.
nlohmann::json provenance_json(const std::filesystem::path& scenario_file,
                               const std::vector<std::string>& overrides, const RunStart& start);

// The SHA-256 of the file's bytes; throws InputError when it cannot be read.
std::string file_sha256(const std::filesystem::path& file);

// The SHA-256 of `bytes` as 64 lowercase hex digits (OpenSSL's EVP digest).
std::string sha256_hex(const std::string& bytes);

}  // namespace cosim
