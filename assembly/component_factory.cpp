#include "cosim/assembly/component_factory.hpp"

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

std::unique_ptr<Component> make_component(ComponentSpec spec, const ComponentRegistry& registry) {
  ParameterMap& p = spec.parameters;
  const ComponentFactory* factory = registry.find(spec.type);
  if (factory == nullptr) {
    p.fail("type", "unknown " + registry.what() + " '" + spec.type +
                       "' (known: " + joined(registry.names()) + ")");
  }
  std::unique_ptr<Component> component;
  try {
    ComponentContext context{spec.name, p};
    component = (*factory)(context);
  } catch (const InputError& e) {
    const std::string what = e.what();
    // Model constructors check relations between parameters; say where they came from.
    if (what.rfind(p.file(), 0) == 0) throw;
    p.fail_here(what);
  }
  p.reject_unknown_keys();
  return component;
}

}  // namespace cosim
