#include "app/run_output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "app/mat_results.hpp"
#include "app/plant_report.hpp"
#include "app/provenance.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/core/error.hpp"
#include "cosim/engine/atomic_file.hpp"
#include "cosim/engine/csv_trace_writer.hpp"

namespace cosim {

void create_output_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create the output folder: " + ec.message());
  // Tried before the run, not found out after it: a folder the files cannot be written into
  // (read-only, another user's) is bad input like any other path.
  const std::filesystem::path probe = dir / (".cosim-write-check-" + std::to_string(::getpid()));
  errno = 0;
  if (!std::ofstream(probe)) {
    throw InputError(dir.string() + ": cannot write into the output folder: " +
                     (errno != 0 ? std::strerror(errno) : "the file system refused a file"));
  }
  std::filesystem::remove(probe, ec);
}

namespace {

// What an unfinished run leaves: its trace up to where it stopped and the summary that
// says why.
void write_unfinished(nlohmann::json summary, const nlohmann::json& provenance,
                      AtomicFile& trace_file, const std::filesystem::path& dir) {
  summary["provenance"] = provenance;
  AtomicFile summary_file(dir / "summary.json");
  summary_file.stream() << summary.dump(2) << "\n";
  trace_file.commit();
  summary_file.commit();
}

// A failed run, then the failure again with the linear loop's verdict when the loop is
// unstable (which explains a blow-up).
[[noreturn]] void write_failure(const ScenarioRun& run, const SimulationError& failure,
                                const nlohmann::json& provenance, AtomicFile& trace_file,
                                const std::filesystem::path& dir) {
  const Stability loop = loop_stability(run);
  write_unfinished(failed_summary_json(run.scenario(), failure, loop, controller_report(run)),
                   provenance, trace_file, dir);
  if (!loop.unstable_poles()) throw;
  throw SimulationError(
      std::string(failure.what()) + "; the linear loop explains it: " + loop.verdict(),
      failure.time_s());
}

}  // namespace

RunOutcome run_and_write(ScenarioRun& run, const std::filesystem::path& dir,
                         const std::vector<std::string>& overrides, bool mat) {
  const Scenario& s = run.scenario();
  const RunStart start;
  AtomicFile trace_file(dir / "trace.csv");
  CsvTraceWriter csv(trace_file.stream());
  RunOutcome outcome;
  try {
    outcome.stats = run.run({&csv});
  } catch (const SimulationError& e) {
    write_failure(run, e, provenance_json(s.file, overrides, start), trace_file, dir);
  } catch (const Interrupted& e) {
    write_unfinished(interrupted_summary_json(s, e, loop_stability(run), controller_report(run)),
                     provenance_json(s.file, overrides, start), trace_file, dir);
    throw;
  }
  static_cast<RunEvaluation&>(outcome) = evaluate_run(run);
  outcome.summary = summary_json(s, outcome, controller_report(run), outcome.stats);
  outcome.summary["provenance"] = provenance_json(s.file, overrides, start);
  outcome.summary["plant"] = plant_report(run);
  AtomicFile summary_file(dir / "summary.json");
  summary_file.stream() << outcome.summary.dump(2) << "\n";
  if (mat) write_results_mat(dir / "results.mat", s.name, run.trace(), outcome.summary["metrics"]);
  trace_file.commit();
  summary_file.commit();
  return outcome;
}

}  // namespace cosim
