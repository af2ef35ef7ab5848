// controller.jitter in a scenario: the distribution of how late each tick is
// (engine/tick_jitter.hpp, docs/timing.md "Sampling jitter").
#pragma once

#include <nlohmann/json.hpp>

#include "cosim/core/parameter_map.hpp"
#include "cosim/engine/tick_jitter.hpp"

namespace cosim {

// {distribution: uniform, max, seed} or {distribution: normal, mean, std, max, seed}, times
// in s; max + delay_s must stay below period_s, so that a late tick's hold still comes
// before the next tick.
TickJitter parse_tick_jitter(ParameterMap m, double period_s, double delay_s);

// As the scenario gives it, for summary.json (times in s).
nlohmann::json describe(const TickJitter& jitter);

}  // namespace cosim
