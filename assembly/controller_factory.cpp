#include "cosim/assembly/controller_factory.hpp"

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

ControllerBuild make_controller(const ControllerSpec& spec, const ControlledPlant& plant,
                                const ControllerRegistry& registry) {
  ParameterMap p = spec.parameters;  // a copy: reading marks keys as known
  const ControllerFactory* factory = registry.find(spec.type);
  if (factory == nullptr) {
    p.fail("type", "unknown " + registry.what() + " '" + spec.type +
                       "' (known: " + joined(registry.names()) + ")");
  }
  ControllerContext context{spec.type, spec.period_s, spec.delay_s, p, plant};
  ControllerBuild b = (*factory)(context);
  p.reject_unknown_keys();
  if (!b.controller && !b.analog_c_of_s) {
    throw Error(registry.what() + " '" + spec.type + "': its factory built no controller");
  }
  return b;
}

}  // namespace cosim
