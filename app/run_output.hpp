// One scenario run with its outputs: runs it, computes the metrics and spec verdicts, and
// writes trace.csv (unless log.trace is false) and summary.json to a folder, each complete or not
// at all (a failed simulation's trace is complete up to the failure, as its summary says). Shared
// by `cosim run` and each variant of `cosim compare`.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/summary.hpp"
#include "cosim/assembly/scenario_run.hpp"

namespace cosim {

struct RunOutcome : RunEvaluation {
  RunStats stats;
  nlohmann::json summary;
};

// Creates the folder (and its parents); throws InputError naming it when that fails.
void create_output_folder(const std::filesystem::path& dir);

// With `mat`, results.mat too (docs/output-files.md). summary.json's provenance names
// the scenario file and the `overrides` the run was built with, and times the run and its
// evaluation. When the simulation fails, the trace up to the failure and a summary.json
// with status "failed" are written, and the SimulationError is rethrown (with the linear
// loop's verdict when it is unstable).
RunOutcome run_and_write(ScenarioRun& run, const std::filesystem::path& dir,
                         const std::vector<std::string>& overrides, bool mat = false);

}  // namespace cosim
