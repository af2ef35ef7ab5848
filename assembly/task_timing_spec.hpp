// A controller's timing in a scenario beyond its period and offset: controller.jitter, the
// distribution of how late each tick is (engine/tick_jitter.hpp, docs/timing.md "Sampling
// jitter"), and controller.execution, how long each computation takes and what the task does
// when one outlasts its period (engine/execution_time.hpp, docs/timing.md "Execution time
// and overruns").
#pragma once

#include <nlohmann/json.hpp>

#include "cosim/core/parameter_map.hpp"
#include "cosim/engine/execution_time.hpp"
#include "cosim/engine/tick_jitter.hpp"

namespace cosim {

// {distribution: uniform, max, seed} or {distribution: normal, mean, std, max, seed}, times
// in s; max + delay_s must stay below period_s, so that a late tick's hold still comes
// before the next tick.
TickJitter parse_tick_jitter(ParameterMap m, double period_s, double delay_s);

// controller.execution: the shortest computation `min` (the computation delay) and the
// spread above it up to `max`, drawn as a jitter is, and `overrun`.
struct ExecutionSpec {
  double min_s = 0.0;
  ExecutionSpread spread;
};

// {min, max, distribution, mean, std, seed, overrun: skip | delay}, times in s, the normal's
// mean and std those of the computation time; min < period_s <= any max.
ExecutionSpec parse_execution_time(ParameterMap m, double period_s);

// As the scenario gives them, for summary.json (times in s).
nlohmann::json describe(const TickJitter& jitter);
nlohmann::json describe(const ExecutionSpec& execution);

}  // namespace cosim
