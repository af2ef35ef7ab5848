// The data behind `cosim analyze --plot`'s figures, written next to bode.csv: the analysis
// itself (analysis.json, analyze's JSON), the poles and zeros to mark (pole_zero.csv) and
// the loop's root locus over a gain factor (root_locus.csv). `cosim plot DIR` redraws the
// figures from these files alone.
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "cosim/analysis/loop_analysis.hpp"

namespace cosim {

// The gain factors of root_locus.csv: 100 per decade from 1e-3 to 1e3 times the design
// gain, and the design point k = 1 exactly.
std::vector<double> root_locus_gains();

// Writes DIR/analysis.json (analyze's JSON), DIR/pole_zero.csv and DIR/root_locus.csv;
// the analysis must have a loop gain.
void write_analyze_data(const LoopAnalysis& analysis, const std::filesystem::path& dir);

// write_analyze_data, then the figures (plot_analyze) from them and DIR/bode.csv.
void write_analyze_figures(const LoopAnalysis& analysis, const std::filesystem::path& dir,
                           std::ostream& out);

}  // namespace cosim
