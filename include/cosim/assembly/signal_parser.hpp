// Signals as written in scenario files: a number (a constant) or a mapping with a type:
//   {type: step, value: 1, time: 0, initial: 0}     {type: ramp, slope: 1, start: 0}
//   {type: sine, amplitude: 1, frequency_hz: 0.5 | omega: 3.14, phase_deg | phase: 0,
//    offset: 0}                                      {type: constant, value: 2}
//   {type: sum, terms: [...]}                        {type: table, points: [[t, v], ...]}
//   {type: impulse, area: 1, time: 0}  (a Dirac delta; a Kronecker delta in discrete time)
//   {type: alternating, amplitude: 1, period: T}     amplitude * (-1)^k
//   {type: geometric, ratio: a, amplitude: 1, period: T}   amplitude * a^k
// The sequences' period defaults to a discrete plant's period; without one the key is
// required.
#pragma once

#include <optional>
#include <string>

#include "cosim/core/parameter_node.hpp"
#include "cosim/core/resource_limits.hpp"
#include "cosim/engine/signal.hpp"

namespace cosim {

// What the signals of one scenario are read with, and what they add up to: a continuous
// run stops its integrator at every step, impulse, table point and sample of a sequence
// (Signal::append_breakpoints), so their count over all the scenario's signals is kept
// within Limit::breakpoints before the run can collect them.
struct SignalReading {
  std::string file;
  ResourceLimits limits;
  double duration_s = 0.0;  // the run the signals drive [s]: a sequence's samples up to it
  // A discrete plant's period: the sequences' default period. Its run is sample by sample,
  // without an integrator, so its signals count no breakpoints.
  std::optional<double> discrete_period_s;
  double breakpoints = 0.0;  // counted so far
};

// The signal at `node`, whose key path is `path` (for the messages).
SignalPtr parse_signal(const ParameterNode& node, const std::string& path, SignalReading& reading);

}  // namespace cosim
