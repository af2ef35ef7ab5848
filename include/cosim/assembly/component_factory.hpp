// Builds a plant component from its scenario entry (plant.components.NAME), reading the
// parameters its type needs and rejecting any other key.
#pragma once

#include <memory>

#include "cosim/assembly/scenario.hpp"
#include "cosim/engine/component.hpp"

namespace cosim {

// Types: converter (tau, v_min, v_max), dc_motor (R, L, k), rotor (J, b).
std::unique_ptr<Component> make_component(ComponentSpec spec);

}  // namespace cosim
