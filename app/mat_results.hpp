// results.mat (`--format mat`): a run's trace and metrics for MATLAB and Octave, written
// by matio as a MAT 5 file (in the module libcosim_mat.so, loaded by the first results.mat). Each
// trace column is a column vector named after it (t, r, y, y_meas, u, then the plant states with
// every character that a MATLAB name cannot hold replaced by '_': motor.i -> motor_i); `metrics` is
// a struct of the summary's metrics (NaN where summary.json has null), `scenario` the scenario's
// name (docs/output-files.md).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cosim/engine/memory_log.hpp"

namespace cosim {

// A valid MATLAB identifier for `name`: letters, digits and '_', starting with a letter,
// at most 63 characters.
std::string matlab_name(const std::string& name);

// Writes the file complete or not at all; throws Error naming it when matio fails.
void write_results_mat(const std::filesystem::path& file, const std::string& scenario_name,
                       const MemoryLog& trace, const nlohmann::json& metrics);

}  // namespace cosim
