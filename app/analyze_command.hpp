// `cosim analyze`: the linear models of a scenario's loop, from the scenario built but
// not run: the plant's continuous model, its ZOH model at the controller period, the
// controller, the closed-loop poles and the loop gain's margins (docs/analyze.md).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace cosim {

class ScenarioRun;

struct AnalyzeRequest {
  std::filesystem::path scenario_file;
  std::vector<std::string> overrides;            // key.path=value
  bool json = false;                             // one JSON object instead of the text report
  bool bode = false;                             // also write the loop gain's bode.csv
  std::optional<std::filesystem::path> out_dir;  // for bode.csv; default results/<name>
  bool plot = false;  // also bode.csv and the figures there (analyze_figures.hpp)
};

// The analysis as one JSON object (keys in docs/analyze.md).
nlohmann::json analyze(const ScenarioRun& run);

// Prints the analysis (text or JSON) and returns 0; throws InputError for bad input, and
// for --bode when the loop has no loop gain.
int analyze_command(const AnalyzeRequest& request, std::ostream& out);

}  // namespace cosim
