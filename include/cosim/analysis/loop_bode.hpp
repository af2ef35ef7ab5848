// The loop gain's Bode diagram as `cosim analyze --bode` writes it to bode.csv: 100 points
// per decade over the range the loop's crossovers and its frequency-domain specs call for,
// with the bounds the loop_gain_min / loop_gain_max specs put on |L| at each point.
#pragma once

#include <vector>

#include "cosim/assembly/scenario.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

struct LoopBode {
  std::vector<double> frequency_rad_s, magnitude_db, phase_deg;
  // One entry per frequency when the scenario has such a spec (NaN where none covers the
  // frequency), empty otherwise.
  std::vector<double> min_bound_db, max_bound_db;
};

// The grid, discrete: the five decades below the Nyquist frequency pi/T, where the response
// ends. Continuous: three decades either side of the crossovers (or 0.01 to 1000 rad/s
// without any), widened to a decade beyond the given ends of the loop-gain specs' ranges so
// that each bound shows over its whole range.
LoopBode loop_bode(const TransferFunction& L, const std::vector<SpecCheck>& specs);

}  // namespace cosim
