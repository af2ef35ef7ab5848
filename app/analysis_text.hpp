// The analyses as `cosim analyze` prints them on the terminal (docs/analyze.md): one
// layout for every report, a section title in the first 13 columns, then its lines as
// label and text; numbers with 6 significant digits, polynomials in descending powers,
// complex numbers as "re+imj".
#pragma once

#include <ostream>

#include "cosim/analysis/discrete_analysis.hpp"
#include "cosim/analysis/loop_analysis.hpp"

namespace cosim {

void print_analysis(std::ostream& out, const LoopAnalysis& analysis);
void print_analysis(std::ostream& out, const DiscreteAnalysis& analysis);

}  // namespace cosim
