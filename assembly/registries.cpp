#include "cosim/assembly/registries.hpp"

#include "cosim/assembly/plugin_component.hpp"
#include "cosim/assembly/plugin_controller.hpp"
#include "cosim/controllers/builtin_controllers.hpp"
#include "cosim/models/builtin_components.hpp"

namespace cosim {

Registries builtin_registries() {
  Registries r;
  add_builtin_components(r.components);
  add_builtin_controllers(r.controllers);
  r.components.add("plugin", make_plugin_component);
  r.controllers.add("plugin", make_plugin_controller);
  return r;
}

Registries& default_registries() {
  static Registries registries = builtin_registries();
  return registries;
}

}  // namespace cosim
