#include "app/commands.hpp"

#include "app/plot_command.hpp"
#include "app/report.hpp"
#include "app/results_folder.hpp"
#include "app/run_output.hpp"
#include "app/scenario_warnings.hpp"
#include "cosim/analysis/comparison.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/analysis/sweep.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"

namespace cosim {

int run_command(const RunRequest& request, std::ostream& out) {
  ScenarioRun run(load_scenario(request.scenario_file, request.overrides, request.limits));
  const Scenario& s = run.scenario();
  print_warnings(s);
  const std::filesystem::path dir =
      request.out_dir.value_or(std::filesystem::path("results") / s.name);
  if (!s.write_trace && (request.plot || request.report)) {
    throw InputError(s.file +
                     ": log.trace: false writes no trace.csv, which --plot and "
                     "--report draw the response from");
  }
  create_output_folder(dir);
  remove_previous_results(dir, ResultsOf::run);
  const std::string trace = s.write_trace ? (dir / "trace.csv").string() : "";
  RunOutcome outcome;
  try {
    outcome = run_and_write(run, dir, request.overrides, request.mat);
  } catch (const SimulationError& e) {
    out << "wrote       " << (trace.empty() ? "" : trace + " (up to the failure), ")
        << (dir / "summary.json").string() << " (status failed)\n";
    throw;
  } catch (const Interrupted& e) {
    out << "wrote       " << (trace.empty() ? "" : trace + " (up to the interruption), ")
        << (dir / "summary.json").string() << " (status interrupted)\n";
    throw;
  }
  print_summary(out, s, outcome, controller_report(run), outcome.stats);
  out << "wrote       " << (trace.empty() ? "" : trace + ", ") << (dir / "summary.json").string()
      << (request.mat ? ", " + (dir / "results.mat").string() : "") << "\n";
  const bool figures = request.report || request.plot;
  if (figures && can_draw_figures(request.report ? "figures and report.html" : "figures")) {
    if (request.report) {
      report_run(request, run, dir, out);
    } else {
      plot_response(dir, out);
    }
  }
  return outcome.status() == RunStatus::ok ? 0 : kExitSpecFailed;
}

int validate_command(const RunRequest& request, std::ostream& out) {
  const ScenarioRun run(load_scenario(request.scenario_file, request.overrides, request.limits));
  const Scenario& s = run.scenario();
  print_warnings(s);
  const std::vector<CompareVariant> variants = s.compare.empty()
                                                   ? std::vector<CompareVariant>{}
                                                   : compare_variants(s, run.has_analog_baseline());
  check_variants(request.scenario_file, request.overrides, variants, request.limits);
  const std::optional<SweepPlan> sweep =
      s.sweep ? std::optional(SweepPlan(*s.sweep)) : std::nullopt;
  if (sweep) check_sweep_runs(request.scenario_file, request.overrides, *sweep, request.limits);
  out << request.scenario_file.string() << ": valid scenario '" << s.name << "': ";
  if (const DiscreteScenario* d = run.discrete()) {
    out << "discrete plant of order " << d->plant().den.size() - 1 << ", " << d->samples()
        << " samples, ";
  } else {
    out << run.plant().state_count() << " states, " << run.plant().input_count() << " inputs, ";
  }
  out << s.specs.size() << " specs";
  if (!variants.empty()) out << ", " << variants.size() << " compare variants";
  if (sweep) out << ", " << sweep->run_count() << " sweep runs";
  out << "\n";
  return 0;
}

}  // namespace cosim
