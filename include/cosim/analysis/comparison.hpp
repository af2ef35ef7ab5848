// The comparison `cosim compare` makes: every variant of a scenario's `compare:` section
// built and run, each judged by its metrics and specs, by the closed loop's poles from
// the linear models and by whether its trace's error grows (stability.hpp). A variant whose
// simulation fails is a result (unstable, with the failure), never a crash.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cosim/analysis/loop_poles.hpp"
#include "cosim/analysis/run_metrics.hpp"
#include "cosim/analysis/stability.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/engine/simulator.hpp"

namespace cosim {

struct CompareVariant {
  std::string label;                     // "method=tustin period=0.05", or "analog baseline"
  std::string folder;                    // label made safe as a folder name
  std::vector<std::string> assignments;  // key.path=value
  std::vector<std::string> locations;    // "file:line" of each value ("" for the baseline's)
};

// Every combination of the values the scenario's `compare:` section lists, in file order
// (the last key varies fastest), each as the `--set` assignments that make it, plus the
// analog baseline when the controller has one (ScenarioRun::has_analog_baseline) and no
// listed variant already runs it.
std::vector<CompareVariant> compare_variants(const Scenario& scenario, bool has_analog_baseline);

// What builds a variant: the command line's overrides, then the variant's assignments.
std::vector<std::string> variant_overrides(const std::vector<std::string>& overrides,
                                           const CompareVariant& variant);

// A variant that ran: the integrator's work, the metrics and the spec verdicts.
struct VariantRun {
  RunStats stats;
  RunEvaluation evaluation;
};

struct VariantResult {
  std::optional<VariantRun> run;  // empty when the simulation failed
  // The run's (both witnesses), or the loop's poles alone when the simulation failed.
  Stability stability;
  nlohmann::json controller;  // controller_report() of the variant
  std::string failure;        // the simulation's error, when it failed

  bool stable() const { return run && stability.stable(); }
};

// The metric of the variant's run; NaN when it failed, when the metric does not exist for
// it (never settled), and when the variant does not report it: a variant whose overrides
// change a spec's parameter reports that metric under another label.
double metric_or_nan(const VariantResult& result, const std::string& name);

// Runs a variant's built run to its end and evaluates it; throws SimulationError when the
// simulation fails. Called on the worker that took the variant, index in the variants.
using VariantRunner =
    std::function<VariantRun(ScenarioRun& run, const CompareVariant& variant, std::size_t index)>;

// In memory, without an observer: run.run() then evaluate_run(run).
VariantRun run_in_memory(ScenarioRun& run, const CompareVariant& variant, std::size_t index);

struct ComparisonOptions {
  unsigned threads = 0;                      // 0: one per core
  ResourceLimits limits = ResourceLimits();  // each variant is loaded within them
  VariantRunner run_variant = run_in_memory;
  std::function<void()> item_done;  // after each variant, on the worker that ran it
};

// Builds every variant without running it; throws the first one's InputError, naming the
// variant and the compare entry that makes it fail, the value that fails on its own
// ("FILE:LINE: compare.controller.discretize: variant 'discretize=tustn': ..."): what
// `cosim validate` checks, and what `cosim compare` checks before it writes anything.
void check_variants(const std::filesystem::path& scenario_file,
                    const std::vector<std::string>& overrides,
                    const std::vector<CompareVariant>& variants,
                    const ResourceLimits& limits = ResourceLimits());

// Builds each variant from the scenario file with the overrides and then its assignments,
// and runs them on the options' threads; the results land at their variant's index, so
// they are the same for any number of threads. A variant's SimulationError is its result;
// any other error (an InputError) stops the comparison and is rethrown.
std::vector<VariantResult> run_variants(const std::filesystem::path& scenario_file,
                                        const std::vector<std::string>& overrides,
                                        const std::vector<CompareVariant>& variants,
                                        const ComparisonOptions& options = {});

}  // namespace cosim
