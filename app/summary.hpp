// What a run reports: the metrics, the spec verdicts, the controller's design and the
// integrator's work, as printed on the terminal and written to summary.json.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "cosim/analysis/run_metrics.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/stop_request.hpp"
#include "cosim/engine/simulator.hpp"

namespace cosim {

// The parts of summary.json that compare.json reports for each variant too.
// Every metric the run reports, by name; null when it does not exist for this run.
nlohmann::json metrics_json(const RunMetrics& metrics);
nlohmann::json specs_json(const std::vector<SpecVerdict>& verdicts);
// "exact" or "cvode": the path that advanced the plant.
const char* solver_name(const SolverChoice& choice);
// The stepper's counts, and for a continuous plant its method and why it was chosen.
nlohmann::json integrator_json(const RunStats& stats);

nlohmann::json summary_json(const Scenario& scenario, const RunEvaluation& evaluation,
                            const nlohmann::json& controller, const RunStats& stats);
// A run whose simulation failed: status "failed", where and why, and what the linear loop
// says (an unstable loop explains a blow-up).
nlohmann::json failed_summary_json(const Scenario& scenario, const SimulationError& failure,
                                   const Stability& loop, const nlohmann::json& controller);
// A run stopped by a signal: status "interrupted", which signal and where.
nlohmann::json interrupted_summary_json(const Scenario& scenario, const Interrupted& stop,
                                        const Stability& loop, const nlohmann::json& controller);

void print_summary(std::ostream& out, const Scenario& scenario, const RunEvaluation& evaluation,
                   const nlohmann::json& controller, const RunStats& stats);

}  // namespace cosim
