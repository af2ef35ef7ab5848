// Figures of a results folder: writes the gnuplot scripts next to the data (plot_scripts)
// and runs gnuplot on them, found on PATH and started without a shell, in the folder.
// `cosim run --plot`, `cosim compare --plot`, `cosim analyze --plot` and `cosim plot DIR`.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

namespace cosim {

// response.png/.svg from DIR's trace.csv and summary.json.
void plot_response(const std::filesystem::path& dir, std::ostream& out);
// compare.png/.svg and compare_metrics.png/.svg from DIR's compare.csv/json and variants.
void plot_compare(const std::filesystem::path& dir, std::ostream& out);
// sweep_histograms and sweep_scatter .png/.svg from DIR's sweep.csv and sweep.json.
void plot_sweep(const std::filesystem::path& dir, std::ostream& out);

// pole_zero, bode and root_locus (.png/.svg) from DIR's analysis.json, pole_zero.csv,
// root_locus.csv and bode.csv (analyze_figures.hpp).
void plot_analyze(const std::filesystem::path& dir, std::ostream& out);

// `cosim plot DIR`: the figures of whatever DIR holds (compare.csv, trace.csv,
// analysis.json, any of them); throws InputError when it holds none. Returns 0.
int plot_command(const std::filesystem::path& dir, std::ostream& out);

// Runs `gnuplot SCRIPT` in DIR, its messages kept off the terminal. Throws InputError
// naming gnuplot when it is not on PATH (the Debian package is gnuplot-nox), Error with
// gnuplot's messages when it fails on the script.
void run_gnuplot(const std::filesystem::path& dir, const std::string& script);

// True when gnuplot is on PATH. Else says on stderr that `what` ("figures") is skipped and
// returns false: --plot and --report add figures to a command, they do not decide its
// exit status (the specs' verdict), and nothing of them is written.
bool can_draw_figures(const std::string& what);

}  // namespace cosim
