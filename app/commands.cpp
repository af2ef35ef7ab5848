#include "app/commands.hpp"

#include "app/plot_command.hpp"
#include "app/report.hpp"
#include "app/run_output.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"

namespace cosim {

int run_command(const RunRequest& request, std::ostream& out) {
  ScenarioRun run(load_scenario(request.scenario_file, request.overrides));
  const Scenario& s = run.scenario();
  const std::filesystem::path dir =
      request.out_dir.value_or(std::filesystem::path("results") / s.name);
  create_output_folder(dir);
  RunOutcome outcome;
  try {
    outcome = run_and_write(run, dir, request.mat);
  } catch (const SimulationError& e) {
    out << "wrote       " << (dir / "trace.csv").string() << " (up to the failure), "
        << (dir / "summary.json").string() << " (status failed)\n";
    throw;
  }
  print_summary(out, s, outcome, controller_report(run), outcome.stats);
  out << "wrote       " << (dir / "trace.csv").string() << ", " << (dir / "summary.json").string()
      << (request.mat ? ", " + (dir / "results.mat").string() : "") << "\n";
  if (request.report) {
    report_run(request, run, dir, out);
  } else if (request.plot) {
    plot_response(dir, out);
  }
  return outcome.status() == RunStatus::ok ? 0 : kExitSpecFailed;
}

int validate_command(const RunRequest& request, std::ostream& out) {
  const ScenarioRun run(load_scenario(request.scenario_file, request.overrides));
  if (const DiscreteScenario* d = run.discrete()) {
    out << request.scenario_file.string() << ": valid scenario '" << run.scenario().name
        << "': discrete plant of order " << d->plant().den.size() - 1 << ", " << d->samples()
        << " samples, " << run.scenario().specs.size() << " specs\n";
    return 0;
  }
  const Plant& plant = run.plant();
  out << request.scenario_file.string() << ": valid scenario '" << run.scenario().name
      << "': " << plant.state_count() << " states, " << plant.input_count() << " inputs, "
      << run.scenario().specs.size() << " specs\n";
  return 0;
}

}  // namespace cosim
