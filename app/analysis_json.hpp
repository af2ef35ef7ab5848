// The analyses as `cosim analyze --json` prints them and analysis.json keeps them: the one
// JSON form of the typed results of analysis/ (keys in docs/analyze.md).
#pragma once

#include <nlohmann/json.hpp>

#include "cosim/analysis/discrete_analysis.hpp"
#include "cosim/analysis/loop_analysis.hpp"

namespace cosim {

nlohmann::json analysis_json(const LoopAnalysis& analysis);
// {"scenario": name, "discrete": {...}}
nlohmann::json analysis_json(const DiscreteAnalysis& analysis);

}  // namespace cosim
