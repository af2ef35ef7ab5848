// The registries a scenario is assembled from: component types and controller types by
// name. default_registries() holds the built-in types; a program adds its own types to it
// (or to a Registries of its own) before it loads the scenarios that name them:
//   cosim::default_registries().components.add("gearbox", make_gearbox);
// Registration is not synchronized: add types before running scenarios on several threads.
#pragma once

#include "cosim/controllers/controller_registry.hpp"
#include "cosim/engine/component_registry.hpp"

namespace cosim {

struct Registries {
  ComponentRegistry components{"component type"};
  ControllerRegistry controllers{"controller type"};
};

// The built-in types (and `plugin`), plus whatever the program added.
Registries& default_registries();

// A Registries with only the built-in types.
Registries builtin_registries();

}  // namespace cosim
