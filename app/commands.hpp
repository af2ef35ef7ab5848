// The `cosim` subcommands. Each returns the process exit status: 0 when every spec
// passes, 1 when one fails, 2 for bad input or usage, 3 when the simulation fails.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cosim/core/resource_limits.hpp"

namespace cosim {

inline constexpr int kExitSpecFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitSimulationFailed = 3;
// Stopped by a signal: 128 + its number, as a shell reports it (SIGINT 130, SIGTERM 143).
inline constexpr int exit_status_of_signal(int signal_number) { return 128 + signal_number; }

struct RunRequest {
  std::filesystem::path scenario_file;
  std::optional<std::filesystem::path> out_dir;  // default: results/<scenario name>
  std::vector<std::string> overrides;            // key.path=value
  bool plot = false;                             // also draw the figures (gnuplot)
  bool report = false;                           // also report.html (and the figures)
  bool mat = false;                              // also write results.mat (--format mat)
  ResourceLimits limits = ResourceLimits();      // the defaults, or raised with --limit
};

// Runs the scenario, writes trace.csv and summary.json (complete or not at all), and with
// `plot` the response figure.
int run_command(const RunRequest& request, std::ostream& out);
// Parses and builds the scenario without running it.
int validate_command(const RunRequest& request, std::ostream& out);

}  // namespace cosim
