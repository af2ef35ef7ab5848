// `cosim analyze` for a scenario with a discrete plant (docs/analyze.md, "Discrete plants"):
// P(z) with its poles and zeros, both difference-equation forms, the controllable canonical
// realization and its check, the controller (a deadbeat design's C(z) or its refusal comes
// from building the scenario), and for the scenario's input the partial fractions of
// Y(z)/z, the closed form as a formula with its transient/steady-state split, and the
// closed form against the recursion; for a state-space plant the free response from x0.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "app/analyze_command.hpp"

namespace cosim {

class ScenarioRun;

// {"scenario": name, "discrete": {...}}; run.discrete() must be set.
nlohmann::json analyze_discrete(const ScenarioRun& run);

void print_discrete_analysis(std::ostream& out, const nlohmann::json& analysis);

// analyze_command for a discrete plant: text or JSON; --bode is refused (InputError).
int analyze_discrete_command(const AnalyzeRequest& request, const ScenarioRun& run,
                             std::ostream& out);

}  // namespace cosim
