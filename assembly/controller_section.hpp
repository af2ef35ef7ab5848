// The controllers of a scenario with a continuous plant: the single `controller:` section,
// or a `controllers:` list whose controllers are wired by name (docs/scenario-format.md,
// "Several controllers"). Errors name the file, the line and the key.
#pragma once

#include "cosim/assembly/scenario.hpp"
#include "cosim/core/parameter_map.hpp"

namespace cosim {

// The single `controller:` section; it drives the plant input `command`.
ControllerSpec parse_controller(ParameterMap m, const Scenario& s);

// The `controllers:` list of root into s.controller (the last, which drives the plant) and
// s.outer_controllers (the others, each the reference of a later one). An outer
// controller whose output no later one reads is a warning in s.warnings.
void parse_controller_list(ParameterMap& root, Scenario& s);

// The ticks of every controller over the run, tick 0 included.
double controller_ticks(const Scenario& s);

}  // namespace cosim
