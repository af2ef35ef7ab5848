// cosim: run, compare, sweep, validate and analyze scenario files, and plot their results.
#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "app/analyze_command.hpp"
#include "app/commands.hpp"
#include "app/compare_command.hpp"
#include "app/plot_command.hpp"
#include "app/progress.hpp"
#include "app/sweep_command.hpp"
#ifdef COSIM_WITH_MPI
#include "app/mpi_ranks.hpp"
#endif
#include "cosim/core/error.hpp"
#include "cosim/core/name_suggestion.hpp"
#include "cosim/core/resource_limits.hpp"
#include "cosim/core/stop_request.hpp"
#include "cosim/core/text.hpp"
#include "cosim/version.hpp"

namespace {

const CLI::App* find_command(const CLI::App& app, const std::string& name) {
  for (const CLI::App* command : app.get_subcommands({})) {
    if (command->get_name() == name) return command;
  }
  return nullptr;
}

// "unknown command 'rnu' (did you mean 'run'?)", for `cosim rnu` and `cosim help rnu`.
std::string unknown_command(const std::string& name, const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands({})) names.push_back(command->get_name());
  const std::optional<std::string> meant = cosim::likely_meant(name, names);
  return "cosim: usage: unknown command '" + name + "' (" +
         (meant ? "did you mean '" + *meant + "'?" : "commands: " + cosim::joined(names)) +
         "; see cosim --help)\n";
}

// The arguments of a command line that are not options, in order.
std::vector<std::string> words(int argc, char** argv) {
  std::vector<std::string> w;
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') w.emplace_back(argv[i]);
  }
  return w;
}

// The command a command line names: its first word (cosim's own options, --help and
// --version, take no value).
std::optional<std::string> command_named(int argc, char** argv) {
  const std::vector<std::string> w = words(argc, argv);
  if (w.empty()) return std::nullopt;
  return w.front();
}

// The command of `cosim help COMMAND`: the word after `help`.
std::optional<std::string> help_topic_named(int argc, char** argv) {
  const std::vector<std::string> w = words(argc, argv);
  if (w.size() < 2) return std::nullopt;
  return w[1];
}

// SIGINT, SIGTERM and SIGHUP ask the runs to stop (core/stop_request.hpp): the simulator
// stops at its next log point and the command removes its temporary files and keeps what
// finished. The handler is reset by its first signal, so a second Ctrl-C ends the process
// at once for a user who does not want to wait.
void record_stop(int signal_number) { cosim::request_stop(signal_number); }

void stop_on_signals() {
  struct sigaction action {};
  action.sa_handler = record_stop;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP})
    sigaction(signal_number, &action, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  // Named here: the usage lines say `cosim`, not the path the binary was started by.
  CLI::App app{"cosim: co-simulation of digital controllers on continuous plants", "cosim"};
  app.require_subcommand(1);
  // Handled while parsing, before the subcommand is required: prints on stdout, exits 0.
  app.set_version_flag("--version", std::string("cosim ") + cosim::kVersion,
                       "print the version and exit");
  // One line on stderr for a usage error, like every other error.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "cosim: usage: " + std::string(e.what()) + " (see cosim --help)\n";
  });
  // Every command is listed, but only the options of those this command line needs are
  // built: building them all was most of `cosim --help`'s start-up (bench/README.md).
  const std::optional<std::string> named = command_named(argc, argv);
  const std::optional<std::string> help_of =
      named == "help" ? help_topic_named(argc, argv) : std::nullopt;
  const auto needs_options = [&](const char* command) {
    return named == command || help_of == command;
  };

  cosim::RunRequest request;
  std::string out_dir;
  std::vector<std::string> limits;  // NAME=N, applied to the defaults in order
  const auto add_limit = [&limits](CLI::App* command) {
    command->add_option("--limit", limits,
                        "raise a resource limit: NAME=N (" + cosim::joined(cosim::limit_names()) +
                            "; docs/scenario-format.md, Limits)");
  };

  std::string format = "csv";
  const auto add_format = [&format](CLI::App* command) {
    command->add_option("--format", format, "csv (default), or mat: also results.mat")
        ->check(CLI::IsMember({"csv", "mat"}));
  };
  unsigned threads = 0;  // compare's

  CLI::App* run = app.add_subcommand("run", "run a scenario and write trace.csv and summary.json");
  if (needs_options("run")) {
    run->add_option("FILE", request.scenario_file, "scenario file (YAML)")->required();
    run->add_option("--out", out_dir, "output folder (default: results/<scenario name>)");
    run->add_option("--set", request.overrides, "override a value of the file: key.path=value");
    run->add_flag("--plot", request.plot, "also draw response.png/.svg with gnuplot");
    run->add_flag("--report", request.report,
                  "also write report.html with the figures (response and analyze figures)");
    add_format(run);
    add_limit(run);
  }

  CLI::App* compare =
      app.add_subcommand("compare", "run every variant of the scenario's compare: section");
  if (needs_options("compare")) {
    compare->add_option("FILE", request.scenario_file, "scenario file (YAML)")->required();
    compare->add_option("--out", out_dir, "output folder (default: results/<scenario name>)");
    compare->add_option("--set", request.overrides, "override a value of the file: key.path=value");
    compare->add_flag("--plot", request.plot,
                      "also draw compare.png/.svg and compare_metrics.png/.svg");
    compare->add_flag("--report", request.report, "also write report.html with the figures");
    add_format(compare);
    compare
        ->add_option("--threads", threads,
                     "run the variants on N threads (default: one per core); the files do "
                     "not depend on it")
        ->check(CLI::Range(1u, 1024u));
    add_limit(compare);
  }

  cosim::SweepRequest sweep_request;
  std::string shard;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "run every run of the scenario's sweep: section, with statistics");
  if (needs_options("sweep")) {
    sweep->add_option("FILE", request.scenario_file, "scenario file (YAML)")->required();
    sweep->add_option("--out", out_dir, "output folder (default: results/<scenario name>)");
    sweep->add_option("--set", request.overrides, "override a value of the file: key.path=value");
    sweep->add_option("--threads", sweep_request.threads, "worker threads (default: one per core)");
    sweep->add_option("--shard", shard, "run only shard I of N: the runs with index % N == I-1");
    sweep->add_flag("--plot", request.plot,
                    "also draw sweep_histograms and sweep_scatter .png/.svg with gnuplot");
    sweep->add_flag("--resume", sweep_request.resume,
                    "keep the runs the folder already holds (an interrupted sweep), run the rest");
    add_limit(sweep);
  }

  std::vector<std::filesystem::path> merge_dirs;
  CLI::App* merge =
      app.add_subcommand("sweep-merge", "merge the folders of a sweep's shards into one");
  if (needs_options("sweep-merge")) {
    merge->add_option("DIR", merge_dirs, "the shards' folders")->required();
    merge->add_option("--out", out_dir, "output folder (required)")->required();
  }

  std::filesystem::path plot_dir;
  CLI::App* plot =
      app.add_subcommand("plot", "draw the figures of a results folder already written");
  if (needs_options("plot")) {
    plot->add_option("DIR", plot_dir,
                     "folder with trace.csv, compare.csv, sweep.json or analysis.json")
        ->required();
  }

  CLI::App* validate = app.add_subcommand("validate", "check a scenario without running it");
  if (needs_options("validate")) {
    validate->add_option("FILE", request.scenario_file, "scenario file (YAML)")->required();
    validate->add_option("--set", request.overrides,
                         "override a value of the file: key.path=value");
    add_limit(validate);
  }

  cosim::AnalyzeRequest analysis;
  std::string analysis_out_dir;
  CLI::App* analyze =
      app.add_subcommand("analyze", "print the loop's linear models, poles and margins");
  if (needs_options("analyze")) {
    analyze->add_option("FILE", analysis.scenario_file, "scenario file (YAML)")->required();
    analyze->add_flag("--json", analysis.json, "print one JSON object instead of text");
    analyze->add_flag("--bode", analysis.bode, "write the loop gain's bode.csv");
    analyze->add_flag("--plot", analysis.plot,
                      "also draw pole_zero, bode and root_locus .png/.svg (writes bode.csv)");
    analyze->add_option("--out", analysis_out_dir, "bode.csv folder (default: results/<name>)");
    analyze->add_option("--set", analysis.overrides,
                        "override a value of the file: key.path=value");
    add_limit(analyze);
  }

  std::string help_topic;
  CLI::App* help = app.add_subcommand("help", "print the help of cosim or of one command");
  if (needs_options("help")) {
    help->add_option("COMMAND", help_topic,
                     "the command: run, compare, sweep, sweep-merge, analyze, validate, plot");
  }

  // CLI11 would call an unknown command a missing one ("A subcommand is required").
  if (named && !find_command(app, *named)) {
    std::cerr << unknown_command(*named, app);
    return cosim::kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : cosim::kExitBadInput;
  }
  if (help->parsed()) {
    const CLI::App* topic = help_topic.empty() ? &app : find_command(app, help_topic);
    if (topic == nullptr) {
      std::cerr << unknown_command(help_topic, app);
      return cosim::kExitBadInput;
    }
    // The formatter itself: App::help() would describe `help`, the command parsed.
    const std::string name = topic == &app ? "cosim" : "cosim " + topic->get_name();
    std::cout << app.get_formatter()->make_help(topic, name, CLI::AppFormatMode::Normal);
    return 0;
  }
  if (!out_dir.empty()) request.out_dir = out_dir;
  request.mat = format == "mat";
  if (!analysis_out_dir.empty()) analysis.out_dir = analysis_out_dir;

#ifdef COSIM_WITH_MPI
  // Under mpirun a sweep's runs go to the ranks; rank 0 alone prints, errors included.
  std::unique_ptr<cosim::SweepRanks> ranks;
  if (sweep->parsed() && cosim::launched_by_mpi()) {
    try {
      ranks = cosim::mpi_ranks();
    } catch (const cosim::Error& e) {
      std::cerr << "cosim: error: " << e.what() << "\n";
      return cosim::kExitSimulationFailed;
    }
    if (ranks->size() > 1) sweep_request.ranks = ranks.get();
  }
  std::ostream nowhere(nullptr);  // a stream without a buffer writes nothing
  std::ostream& errors = !ranks || ranks->writes_results() ? std::cerr : nowhere;
#else
  std::ostream& errors = std::cerr;
#endif
  stop_on_signals();
  try {
    for (const std::string& limit : limits) cosim::apply_limit(request.limits, limit);
    analysis.limits = request.limits;
    const int status = [&] {
      if (run->parsed()) return cosim::run_command(request, std::cout);
      if (analyze->parsed()) return cosim::analyze_command(analysis, std::cout);
      if (compare->parsed()) {
        return cosim::compare_command(request, std::cout, threads, cosim::stderr_if_terminal());
      }
      if (plot->parsed()) return cosim::plot_command(plot_dir, std::cout);
      if (sweep->parsed()) {
        sweep_request.run = request;
        if (!shard.empty()) sweep_request.shard = cosim::parse_shard(shard);
        return cosim::sweep_command(sweep_request, std::cout, cosim::stderr_if_terminal());
      }
      if (merge->parsed()) return cosim::sweep_merge_command(merge_dirs, out_dir, std::cout);
      return cosim::validate_command(request, std::cout);
    }();
    // A signal after the last simulation step: the files are complete, the caller asked
    // to stop all the same.
    if (const int signal_number = cosim::stop_requested()) {
      errors << "cosim: interrupted by " << cosim::signal_name(signal_number)
             << " after the work was done; its files are complete\n";
      return cosim::exit_status_of_signal(signal_number);
    }
    return status;
  } catch (const cosim::Interrupted& e) {
    errors << "cosim: " << e.what() << "\n";
    return cosim::exit_status_of_signal(e.signal_number());
  } catch (const cosim::InputError& e) {
    errors << "cosim: error: " << e.what() << "\n";
    return cosim::kExitBadInput;
  } catch (const cosim::SimulationError& e) {
    errors << "cosim: simulation failed: " << e.what() << "\n";
    return cosim::kExitSimulationFailed;
  } catch (const std::bad_alloc&) {
    // The limits keep every known way there out of reach; whatever is left asked for more
    // memory than the machine has, which is the input's doing, not the simulation's.
    errors << "cosim: error: out of memory: the scenario asks for more than this machine "
              "has (see the limits in docs/scenario-format.md)\n";
    return cosim::kExitBadInput;
  } catch (const std::exception& e) {
    errors << "cosim: error: " << e.what() << "\n";
    return cosim::kExitSimulationFailed;
  }
}
