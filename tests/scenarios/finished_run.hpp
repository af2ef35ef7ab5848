// A scenario file run to its end, with its trace in memory, the metrics and spec verdicts of the
// run (analysis/run_metrics), as the scenario tests read them.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cosim/analysis/run_metrics.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"

namespace cosim::test {

struct FinishedRun {
  std::unique_ptr<ScenarioRun> run;
  MemoryLog trace;  // every output point
  RunStats stats;
  RunMetrics metrics;
  std::vector<SpecVerdict> verdicts;
};

inline FinishedRun run_to_end(const std::string& file,
                              const std::vector<std::string>& overrides = {}) {
  FinishedRun r;
  r.run = std::make_unique<ScenarioRun>(load_scenario(file, overrides));
  r.stats = r.run->run({&r.trace});
  RunEvaluation e = evaluate_run(*r.run);
  r.metrics = std::move(e.metrics);
  r.verdicts = std::move(e.verdicts);
  return r;
}

}  // namespace cosim::test
