#include "app/analyze_command.hpp"
#include "app/scenario_warnings.hpp"

#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "app/analysis_json.hpp"
#include "app/analysis_text.hpp"
#include "app/analyze_figures.hpp"
#include "app/analyze_views.hpp"
#include "app/commands.hpp"
#include "app/plot_command.hpp"
#include "app/results_folder.hpp"
#include "app/run_output.hpp"
#include "cosim/analysis/discrete_analysis.hpp"
#include "cosim/analysis/frequency_specs.hpp"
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

// A Bode table to write: the loop's gain with the bounds of the loop-gain specs on it.
struct BodeTable {
  std::string file;  // bode.csv, or bode_NAME.csv for a loop of several
  const TransferFunction* L;
  std::vector<SpecCheck> specs;
};

// The scenario's loop's bode.csv; with the loop lifted (several controllers, or one with
// several commands), bode_NAME.csv for each loop that has a gain, NAME its controller's
// name (NAME.INPUT, or INPUT for the single controller:, when broken at one of several
// commands: analyze_views.hpp), with the bounds of the specs that read it. Throws
// InputError when there is none.
std::vector<BodeTable> bode_tables(const AnalyzeRequest& request, const LoopAnalysis& a,
                                   const std::vector<SpecCheck>& specs) {
  const std::string option = request.plot ? ": --plot" : ": --bode";
  if (a.cascade_loops.empty()) {
    if (!a.loop_gain) {
      throw InputError(request.scenario_file.string() + option +
                       ": the scenario's loop has no loop gain (no controller, or state feedback "
                       "over part of the states)");
    }
    return {{"bode.csv", &a.loop_gain->gain.L, specs}};
  }
  std::vector<BodeTable> tables;
  for (const CascadeLoopAnalysis& loop : a.cascade_loops) {
    if (!loop.loop_gain) continue;
    std::vector<SpecCheck> on_loop;
    for (const SpecCheck& spec : specs) {
      if (spec_reads_loop(spec, loop.name, loop.command)) on_loop.push_back(spec);
    }
    const std::string name = loop_file_name(loop.name, loop.command);
    tables.push_back({name.empty() ? "bode.csv" : "bode_" + name + ".csv", &loop.loop_gain->gain.L,
                      std::move(on_loop)});
  }
  if (tables.empty()) {
    throw InputError(request.scenario_file.string() + option +
                     ": none of the scenario's loops has a loop gain (cosim analyze says why)");
  }
  return tables;
}

// Where the Bode tables go, the folder created and the earlier analyze files removed.
std::filesystem::path bode_folder(const AnalyzeRequest& request, const ScenarioRun& run) {
  const std::filesystem::path dir =
      request.out_dir.value_or(std::filesystem::path("results") / run.scenario().name);
  create_output_folder(dir);
  remove_previous_results(dir, ResultsOf::analyze);
  return dir;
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
  std::optional<std::filesystem::path> dir;
  std::vector<std::filesystem::path> written;
  if (request.bode || request.plot) {
    const std::vector<BodeTable> tables = bode_tables(request, analysis, run.scenario().specs);
    dir = bode_folder(request, run);
    for (const BodeTable& table : tables) {
      written.push_back(*dir / table.file);
      write_bode_csv(loop_bode(*table.L, table.specs), written.back());
    }
  }
  if (request.json) {
    out << analysis_json(analysis).dump(2) << "\n";
  } else {
    print_analysis(out, analysis);
    for (const std::filesystem::path& file : written)
      out << "wrote        " << file.string() << "\n";
  }
  if (request.plot && can_draw_figures("figures")) {
    // The figures' line would break the one JSON object --json prints.
    std::ostringstream quiet;
    write_analyze_figures(analysis, *dir, request.json ? quiet : out);
  }
  // As `cosim run` does: an unstable closed loop fails.
  return analysis.closed_loop && !analysis.closed_loop->stable() ? kExitSpecFailed : 0;
}

}  // namespace cosim
