// The frequency-domain specs (docs/metrics.md), checked on the linear loop gain L rather
// than on the trace: loop_gain_min (the least 20 log10 |L| over a frequency range),
// loop_gain_max (the greatest) and phase_margin_min (the phase margin in deg). A discrete
// loop is evaluated up to its Nyquist frequency pi/T only. And return_difference_min, on a
// several-command controller's return difference I + L(z) (cascade_loop_gains.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cosim/assembly/scenario.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

struct FrequencySpecValue {
  double value;                    // dB or deg; NaN when it does not exist (then it fails)
  std::optional<double> at_rad_s;  // where the worst value occurs (the gain crossover for PM)
  std::string note;                // e.g. the range cut at the Nyquist frequency
};

bool is_frequency_spec(const SpecCheck& spec);

// return_difference_min: the least singular value of a several-command controller's return
// difference (cascade_loop_gains.hpp), not a property of one L; evaluated where that is.
bool is_return_difference_spec(const SpecCheck& spec);

// Whether a spec names the loop whose gain it reads (spec.loop or spec.command set): one of
// a lifted loop's gains, not the scenario's one L.
bool names_loop(const SpecCheck& spec);

// Whether a frequency-domain spec that names a loop (spec.loop or spec.command set) reads
// the gain of controller `loop` broken at `command` ("" for a controller of one command).
bool spec_reads_loop(const SpecCheck& spec, const std::string& loop, const std::string& command);

FrequencySpecValue evaluate_frequency_spec(const SpecCheck& spec, const TransferFunction& L);

// The bound [dB] that loop_gain_min (lower = true) or loop_gain_max specs put on |L| at
// w_rad_s, the strictest where several cover it; NaN where none does.
double loop_gain_bound_db(const std::vector<SpecCheck>& specs, bool lower, double w_rad_s);

}  // namespace cosim
