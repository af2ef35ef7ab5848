// Plant component types by name (the `type` of plant.components.NAME). A factory builds one
// component from its name and its parameters; keys the factory did not read are refused
// after it returns, with the file, line and key.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "cosim/core/parameter_map.hpp"
#include "cosim/core/registry.hpp"
#include "cosim/engine/component.hpp"

namespace cosim {

struct ComponentContext {
  std::string name;          // the component's name in the scenario
  ParameterMap& parameters;  // its keys, `type` already read
};

using ComponentFactory = std::function<std::unique_ptr<Component>(ComponentContext&)>;
using ComponentRegistry = Registry<ComponentFactory>;

}  // namespace cosim
