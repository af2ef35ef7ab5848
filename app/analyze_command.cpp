#include "app/analyze_command.hpp"
#include "app/scenario_warnings.hpp"

#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "app/analysis_json.hpp"
#include "app/analysis_text.hpp"
#include "app/analyze_figures.hpp"
#include "app/commands.hpp"
#include "app/plot_command.hpp"
#include "app/results_folder.hpp"
#include "app/run_output.hpp"
#include "cosim/analysis/discrete_analysis.hpp"
#include "cosim/analysis/loop_analysis.hpp"
#include "cosim/analysis/loop_bode.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "cosim/engine/atomic_file.hpp"

namespace cosim {

namespace {

// With loop_gain_min / loop_gain_max specs, their bounds as columns min_bound_db and
// max_bound_db: nan where their range does not reach.
void write_bode_csv(const LoopBode& bode, const std::filesystem::path& file) {
  const bool lower = !bode.min_bound_db.empty(), upper = !bode.max_bound_db.empty();
  std::ostringstream csv;
  const auto write_bound = [&](double b) {
    if (std::isnan(b)) {
      csv << ",nan";
    } else {
      csv << "," << b;
    }
  };
  csv << std::setprecision(12) << "frequency_rad_s,magnitude_db,phase_deg"
      << (lower ? ",min_bound_db" : "") << (upper ? ",max_bound_db" : "") << "\n";
  for (std::size_t i = 0; i < bode.frequency_rad_s.size(); ++i) {
    csv << bode.frequency_rad_s[i] << "," << bode.magnitude_db[i] << "," << bode.phase_deg[i];
    if (lower) write_bound(bode.min_bound_db[i]);
    if (upper) write_bound(bode.max_bound_db[i]);
    csv << "\n";
  }
  write_file_atomically(file, csv.str());
}

// Where bode.csv goes, the folder created; throws InputError when there is no loop gain.
std::filesystem::path bode_file(const AnalyzeRequest& request, const ScenarioRun& run,
                                const std::optional<LoopGainAnalysis>& gain) {
  if (!gain) {
    throw InputError(request.scenario_file.string() + (request.plot ? ": --plot" : ": --bode") +
                     ": the scenario's loop has no loop gain (no controller, or state feedback "
                     "over part of the states)");
  }
  const std::filesystem::path dir =
      request.out_dir.value_or(std::filesystem::path("results") / run.scenario().name);
  create_output_folder(dir);
  remove_previous_results(dir, ResultsOf::analyze);
  return dir / "bode.csv";
}

// A discrete plant's report is text and JSON only.
int analyze_discrete_plant(const AnalyzeRequest& request, const ScenarioRun& run,
                           std::ostream& out) {
  if (request.bode || request.plot) {
    throw InputError(request.scenario_file.string() + (request.plot ? ": --plot" : ": --bode") +
                     ": not available for a discrete plant yet (its report is text and JSON; "
                     "`cosim run --plot` draws its response)");
  }
  const DiscreteAnalysis analysis = analyze_discrete(run);
  if (request.json) {
    out << analysis_json(analysis).dump(2) << "\n";
  } else {
    print_analysis(out, analysis);
  }
  return analysis.loop && !analysis.loop->poles.stable() ? kExitSpecFailed : 0;
}

}  // namespace

int analyze_command(const AnalyzeRequest& request, std::ostream& out) {
  const ScenarioRun run(load_scenario(request.scenario_file, request.overrides, request.limits));
  print_warnings(run.scenario());
  if (run.discrete()) return analyze_discrete_plant(request, run, out);
  const LoopAnalysis analysis = analyze_loop(run);
  std::optional<std::filesystem::path> bode;
  if (request.bode || request.plot) {
    bode = bode_file(request, run, analysis.loop_gain);
    write_bode_csv(loop_bode(analysis.loop_gain->gain.L, run.scenario().specs), *bode);
  }
  if (request.json) {
    out << analysis_json(analysis).dump(2) << "\n";
  } else {
    print_analysis(out, analysis);
    if (bode) out << "wrote        " << bode->string() << "\n";
  }
  if (request.plot && can_draw_figures("figures")) {
    // The figures' line would break the one JSON object --json prints.
    std::ostringstream quiet;
    write_analyze_figures(analysis, bode->parent_path(), request.json ? quiet : out);
  }
  // As `cosim run` does: an unstable closed loop fails.
  return analysis.closed_loop && !analysis.closed_loop->stable() ? kExitSpecFailed : 0;
}

}  // namespace cosim
