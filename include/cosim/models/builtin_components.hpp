// The component types cosim ships: converter, dc_motor, rotor, and the linear models
// state_space, transfer_function, zpk.
#pragma once

#include "cosim/engine/component_registry.hpp"

namespace cosim {

void add_builtin_components(ComponentRegistry& registry);

}  // namespace cosim
