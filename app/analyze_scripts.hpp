// The gnuplot script of `cosim analyze --plot`'s figures (analyze.gp), written next to the
// data it draws (analysis.json, pole_zero.csv, root_locus.csv, bode.csv) like the run and
// compare scripts (plot_scripts.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/plot_scripts.hpp"

namespace cosim {

inline constexpr FigureSize kPoleZeroFigure{1300, 760};
inline constexpr FigureSize kBodeFigure{1100, 800};
inline constexpr FigureSize kRootLocusFigure{900, 750};

// DIR/analyze.gp, drawing pole_zero, bode and root_locus (.png/.svg) for each loop of
// analysis.json that has a gain (analyze_views.hpp: pole_zero_speed, ... for a lifted
// loop's). Returns the figures' names; throws InputError when there is none.
std::vector<std::string> write_analyze_script(const std::filesystem::path& dir);

}  // namespace cosim
