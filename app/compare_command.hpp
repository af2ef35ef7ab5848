// `cosim compare FILE`: runs every variant of the scenario's `compare:` section on the
// same continuous plant, in parallel on the machine's cores (the results do not depend on
// how many), and reports them side by side: the closed loop's poles from the linear
// models, whether the loop is stable (from the poles and from the trace), the step
// metrics and the specs. Writes compare.csv, compare.json and each variant's trace.csv
// and summary.json under variants/. A variant whose simulation fails is reported as
// unstable, never as a crash. The comparison itself is the library's
// (cosim/analysis/comparison.hpp); this renders it.
#pragma once

#include <ostream>

#include "app/commands.hpp"

namespace cosim {

// Returns 0 when every variant ran (its specs are results, not errors). threads 0: one per
// core. progress_terminal: where the progress line goes (app/progress.hpp), or nullptr.
int compare_command(const RunRequest& request, std::ostream& out, unsigned threads = 0,
                    std::ostream* progress_terminal = nullptr);

}  // namespace cosim
