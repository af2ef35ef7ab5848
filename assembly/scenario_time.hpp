// Times as a scenario writes them [s], checked against the engine's clock, which counts
// whole nanoseconds in 64 bits (engine/sim_time.hpp) and rounds every time once: a value
// it cannot hold is refused at its key, with the value as %.9g, not later without a line.
#pragma once

#include <string_view>

#include "cosim/core/parameter_map.hpp"

namespace cosim {

// A duration or a period: > 0, at least 1 ns once rounded, at most about 292 years.
double time_span(ParameterMap& m, std::string_view key);

// A time from the start (an offset, a delay): >= 0, at most about 292 years.
double time_point(ParameterMap& m, std::string_view key);

// The ticks of a task at `period` over [0, duration], tick 0 included: duration / period + 1
// rounded down as the engine counts them (engine/signal.hpp, sample_index), as a double,
// since it may be far beyond any integer.
double ticks_over(double duration_s, double period_s);

}  // namespace cosim
