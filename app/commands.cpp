#include "app/commands.hpp"

#include "app/scenario_run.hpp"
#include "app/summary.hpp"
#include "engine/atomic_file.hpp"
#include "engine/csv_trace_writer.hpp"
#include "engine/error.hpp"

namespace cosim {

int run_command(const RunRequest& request, std::ostream& out) {
  ScenarioRun run(load_scenario(request.scenario_file, request.overrides));
  const Scenario& s = run.scenario();
  const std::filesystem::path dir =
      request.out_dir.value_or(std::filesystem::path("results") / s.name);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create the output folder: " + ec.message());

  AtomicFile trace_file(dir / "trace.csv");
  CsvTraceWriter csv(trace_file.stream());
  const RunStats stats = run.run({&csv});
  const MemoryLog& log = run.trace();
  const StepMetrics metrics = compute_step_metrics(log.t_s, log.r, log.y, log.u);
  const auto verdicts = check_specs(s.specs, metrics);
  const nlohmann::json summary =
      summary_json(s, metrics, verdicts, run.controller_description(), stats);

  AtomicFile summary_file(dir / "summary.json");
  summary_file.stream() << summary.dump(2) << "\n";
  trace_file.commit();
  summary_file.commit();

  print_summary(out, s, metrics, verdicts, run.controller_description(), stats);
  out << "wrote       " << (dir / "trace.csv").string() << ", " << (dir / "summary.json").string()
      << "\n";
  const bool all_pass =
      std::all_of(verdicts.begin(), verdicts.end(), [](const SpecVerdict& v) { return v.pass; });
  return all_pass ? 0 : kExitSpecFailed;
}

int validate_command(const RunRequest& request, std::ostream& out) {
  const ScenarioRun run(load_scenario(request.scenario_file, request.overrides));
  const Plant& plant = run.plant();
  out << request.scenario_file.string() << ": valid scenario '" << run.scenario().name
      << "': " << plant.state_count() << " states, " << plant.input_count() << " inputs, "
      << run.scenario().specs.size() << " specs\n";
  return 0;
}

}  // namespace cosim
