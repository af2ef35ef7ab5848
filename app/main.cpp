// cosim: run, compare, validate and analyze scenario files, and plot their results.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/analyze_command.hpp"
#include "app/commands.hpp"
#include "app/compare_command.hpp"
#include "app/plot_command.hpp"
#include "app/progress.hpp"
#include "cosim/core/error.hpp"
#include "cosim/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cosim: co-simulation of digital controllers on continuous plants"};
  app.require_subcommand(1);
  // Handled while parsing, before the subcommand is required: prints on stdout, exits 0.
  app.set_version_flag("--version", std::string("cosim ") + cosim::kVersion,
                       "print the version and exit");
  // One line on stderr for a usage error, like every other error.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "cosim: usage: " + std::string(e.what()) + " (see cosim --help)\n";
  });
  cosim::RunRequest request;
  std::string out_dir;

  CLI::App* run = app.add_subcommand("run", "run a scenario and write trace.csv and summary.json");
  run->add_option("FILE", request.scenario_file, "scenario file (YAML)")->required();
  run->add_option("--out", out_dir, "output folder (default: results/<scenario name>)");
  run->add_option("--set", request.overrides, "override a value of the file: key.path=value");
  run->add_flag("--plot", request.plot, "also draw response.png/.svg with gnuplot");
  run->add_flag("--report", request.report,
                "also write report.html with the figures (response and analyze figures)");
  std::string format = "csv";
  const auto add_format = [&format](CLI::App* command) {
    command->add_option("--format", format, "csv (default), or mat: also results.mat")
        ->check(CLI::IsMember({"csv", "mat"}));
  };
  add_format(run);

  CLI::App* compare =
      app.add_subcommand("compare", "run every variant of the scenario's compare: section");
  compare->add_option("FILE", request.scenario_file, "scenario file (YAML)")->required();
  compare->add_option("--out", out_dir, "output folder (default: results/<scenario name>)");
  compare->add_option("--set", request.overrides, "override a value of the file: key.path=value");
  compare->add_flag("--plot", request.plot,
                    "also draw compare.png/.svg and compare_metrics.png/.svg");
  compare->add_flag("--report", request.report, "also write report.html with the figures");
  add_format(compare);

  std::filesystem::path plot_dir;
  CLI::App* plot =
      app.add_subcommand("plot", "draw the figures of a results folder already written");
  plot->add_option("DIR", plot_dir, "folder with trace.csv or compare.csv")->required();

  CLI::App* validate = app.add_subcommand("validate", "check a scenario without running it");
  validate->add_option("FILE", request.scenario_file, "scenario file (YAML)")->required();
  validate->add_option("--set", request.overrides, "override a value of the file: key.path=value");

  cosim::AnalyzeRequest analysis;
  std::string analysis_out_dir;
  CLI::App* analyze =
      app.add_subcommand("analyze", "print the loop's linear models, poles and margins");
  analyze->add_option("FILE", analysis.scenario_file, "scenario file (YAML)")->required();
  analyze->add_flag("--json", analysis.json, "print one JSON object instead of text");
  analyze->add_flag("--bode", analysis.bode, "write the loop gain's bode.csv");
  analyze->add_flag("--plot", analysis.plot,
                    "also draw pole_zero, bode and root_locus .png/.svg (writes bode.csv)");
  analyze->add_option("--out", analysis_out_dir, "bode.csv folder (default: results/<name>)");
  analyze->add_option("--set", analysis.overrides, "override a value of the file: key.path=value");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : cosim::kExitBadInput;
  }
  if (!out_dir.empty()) request.out_dir = out_dir;
  request.mat = format == "mat";
  if (!analysis_out_dir.empty()) analysis.out_dir = analysis_out_dir;

  try {
    if (run->parsed()) return cosim::run_command(request, std::cout);
    if (analyze->parsed()) return cosim::analyze_command(analysis, std::cout);
    if (compare->parsed()) {
      return cosim::compare_command(request, std::cout, 0, cosim::stderr_if_terminal());
    }
    if (plot->parsed()) return cosim::plot_command(plot_dir, std::cout);
    return cosim::validate_command(request, std::cout);
  } catch (const cosim::InputError& e) {
    std::cerr << "cosim: error: " << e.what() << "\n";
    return cosim::kExitBadInput;
  } catch (const cosim::SimulationError& e) {
    std::cerr << "cosim: simulation failed: " << e.what() << "\n";
    return cosim::kExitSimulationFailed;
  } catch (const std::exception& e) {
    std::cerr << "cosim: error: " << e.what() << "\n";
    return cosim::kExitSimulationFailed;
  }
}
