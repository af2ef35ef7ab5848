// The component types cosim ships: converter, dc_motor, rotor.
#pragma once

#include "cosim/engine/component_registry.hpp"

namespace cosim {

void add_builtin_components(ComponentRegistry& registry);

}  // namespace cosim
