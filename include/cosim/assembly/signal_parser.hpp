// Signals as written in scenario files: a number (a constant) or a mapping with a type:
//   {type: step, value: 1, time: 0, initial: 0}     {type: ramp, slope: 1, start: 0}
//   {type: sine, amplitude: 1, frequency_hz: 0.5 | omega: 3.14, phase_deg | phase: 0,
//    offset: 0}                                      {type: constant, value: 2}
//   {type: sum, terms: [...]}                        {type: table, points: [[t, v], ...]}
//   {type: impulse, area: 1, time: 0}  (a Dirac delta; a Kronecker delta in discrete time)
//   {type: alternating, amplitude: 1, period: T}     amplitude * (-1)^k
//   {type: geometric, ratio: a, amplitude: 1, period: T}   amplitude * a^k
// The sequences' period defaults to sample_period_s (a discrete plant's period) when given;
// without it the key is required.
#pragma once

#include <optional>
#include <string>

#include "cosim/core/parameter_node.hpp"
#include "cosim/engine/signal.hpp"

namespace cosim {

SignalPtr parse_signal(const ParameterNode& node, const std::string& file, const std::string& path,
                       std::optional<double> sample_period_s = std::nullopt);

}  // namespace cosim
