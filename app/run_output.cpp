#include "app/run_output.hpp"

#include "app/mat_results.hpp"
#include "app/plant_report.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/core/error.hpp"
#include "cosim/engine/atomic_file.hpp"
#include "cosim/engine/csv_trace_writer.hpp"

namespace cosim {

void create_output_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create the output folder: " + ec.message());
}

RunOutcome run_and_write(ScenarioRun& run, const std::filesystem::path& dir, bool mat) {
  const Scenario& s = run.scenario();
  AtomicFile trace_file(dir / "trace.csv");
  CsvTraceWriter csv(trace_file.stream());
  RunOutcome outcome;
  outcome.stats = run.run({&csv});
  static_cast<RunEvaluation&>(outcome) = evaluate_run(run);
  outcome.summary =
      summary_json(s, outcome.metrics, outcome.verdicts, controller_report(run), outcome.stats);
  outcome.summary["plant"] = plant_report(run);
  AtomicFile summary_file(dir / "summary.json");
  summary_file.stream() << outcome.summary.dump(2) << "\n";
  if (mat) write_results_mat(dir / "results.mat", s.name, run.trace(), outcome.summary["metrics"]);
  trace_file.commit();
  summary_file.commit();
  return outcome;
}

}  // namespace cosim
