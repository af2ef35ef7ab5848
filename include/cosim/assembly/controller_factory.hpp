// Builds the controller of a scenario (the `controller:` section) through the registry of
// controller types, for the plant as the assembly modelled it, and refuses the keys its
// factory did not read.
#pragma once

#include "cosim/assembly/scenario.hpp"
#include "cosim/controllers/controller_registry.hpp"

namespace cosim {

ControllerBuild make_controller(const ControllerSpec& spec, const ControlledPlant& plant,
                                const ControllerRegistry& registry);

}  // namespace cosim
