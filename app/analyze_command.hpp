// `cosim analyze`: the linear models of a scenario's loop, from the scenario built but
// not run: the plant's continuous model, its ZOH model at the controller period, the
// controller, the closed-loop poles and the loop gain's margins (docs/analyze.md).
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cosim/core/resource_limits.hpp"

namespace cosim {

struct AnalyzeRequest {
  std::filesystem::path scenario_file;
  std::vector<std::string> overrides;            // key.path=value
  bool json = false;                             // one JSON object instead of the text report
  bool bode = false;                             // also write the loop gain's bode.csv
  std::optional<std::filesystem::path> out_dir;  // for bode.csv; default results/<name>
  bool plot = false;  // also bode.csv and the figures there (analyze_figures.hpp)
  ResourceLimits limits = ResourceLimits();  // the defaults, or raised with --limit
};

// Prints the analysis (analysis/loop_analysis.hpp or, for a discrete plant,
// analysis/discrete_analysis.hpp) as text or JSON and returns 0, or 1 (kExitSpecFailed)
// when the closed loop is unstable; throws InputError for bad
// input, and for --bode when the loop has no loop gain or the plant is discrete.
int analyze_command(const AnalyzeRequest& request, std::ostream& out);

}  // namespace cosim
