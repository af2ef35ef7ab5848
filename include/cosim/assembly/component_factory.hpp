// Builds a plant component from its scenario entry (plant.components.NAME) through the
// registry of component types, and refuses the keys its factory did not read.
#pragma once

#include <memory>

#include "cosim/assembly/scenario.hpp"
#include "cosim/engine/component_registry.hpp"

namespace cosim {

std::unique_ptr<Component> make_component(ComponentSpec spec, const ComponentRegistry& registry);

}  // namespace cosim
