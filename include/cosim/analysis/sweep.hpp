// The runs of `cosim sweep` (docs/sweeps.md): each planned run built from the scenario
// file with the command line's overrides and then its swept values, run, judged, and
// reduced to one row of numbers (its trace dropped), on the work queue's threads. A run
// that cannot be built or whose simulation fails is a row with status failed, never a
// stopped sweep.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cosim/analysis/comparison.hpp"
#include "cosim/analysis/run_metrics.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/sweep_plan.hpp"
#include "cosim/core/resource_limits.hpp"

namespace cosim {

// What every row reports, from the scenario as the command line gives it.
struct SweepColumns {
  std::vector<std::string> keys;     // SweepPlan::keys()
  std::vector<std::string> metrics;  // reported_metric_names(scenario)
  std::vector<SpecCheck> specs;      // the scenario's, in file order
};
SweepColumns sweep_columns(const Scenario& scenario, const SweepPlan& plan);

// "peak <= 12", "steady_state_error >= -0.001": a spec as a column name.
std::string spec_label(const SpecCheck& spec);

// One run of the sweep, as sweep.csv holds it.
struct SweepRow {
  std::size_t index = 0;
  std::vector<std::string> values;  // the swept values' texts, in SweepColumns::keys order
  RunStatus status = RunStatus::failed;
  std::vector<double> metrics;  // in SweepColumns::metrics order; NaN where undefined
  std::vector<bool> passes;     // in SweepColumns::specs order
  std::string error;            // why a failed run failed (one line)
};

// Runs a built run to its end and evaluates it (throws SimulationError when it fails):
// in memory by default, or writing its files (keep_traces: all).
using SweepRunner = std::function<VariantRun(ScenarioRun& run, const SweepRunPlan& plan)>;
VariantRun run_sweep_run_in_memory(ScenarioRun& run, const SweepRunPlan& plan);

struct SweepOptions {
  unsigned threads = 0;  // 0: one per core
  SweepRunner runner = run_sweep_run_in_memory;
  ResourceLimits limits = ResourceLimits();       // each run is loaded within them
  std::function<void(const SweepRow&)> row_done;  // after each run, on its worker
};

// The overrides that build run `plan`: the command line's, then its swept values.
std::vector<std::string> sweep_run_overrides(const std::vector<std::string>& overrides,
                                             const SweepRunPlan& plan);

// Builds every grid point's run with the drawn keys at their distributions' centres
// (SweepPlan::centre_run) without running it; throws the first one's InputError, naming
// it ("FILE: sweep: grid point 3 (controller.period=0.05 ...): ..."). What `cosim
// validate` checks and `cosim sweep` checks before it writes anything: a wrong key or grid
// value. A draw the scenario refuses (a negative resistance) is that run's failed row.
void check_sweep_runs(const std::filesystem::path& scenario_file,
                      const std::vector<std::string>& overrides, const SweepPlan& plan,
                      const ResourceLimits& limits = ResourceLimits());

// One run: built, run by `runner` and reduced to its row (failed when it cannot be built
// or its simulation fails). What each worker of run_sweep, or each MPI rank, does.
SweepRow run_sweep_row(const std::filesystem::path& scenario_file,
                       const std::vector<std::string>& overrides, const SweepRunPlan& plan,
                       const SweepColumns& columns, const SweepRunner& runner,
                       const ResourceLimits& limits = ResourceLimits());

// Runs the planned runs of `indices`; the rows come back in the order of `indices`.
std::vector<SweepRow> run_sweep(const std::filesystem::path& scenario_file,
                                const std::vector<std::string>& overrides, const SweepPlan& plan,
                                const SweepColumns& columns,
                                const std::vector<std::size_t>& indices,
                                const SweepOptions& options = {});

}  // namespace cosim
