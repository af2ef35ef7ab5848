// The controller types cosim ships: state_feedback, transfer_function, continuous, pid,
// deadbeat.
#pragma once

#include "cosim/controllers/controller_registry.hpp"

namespace cosim {

void add_builtin_controllers(ControllerRegistry& registry);

}  // namespace cosim
