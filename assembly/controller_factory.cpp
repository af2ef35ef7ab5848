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
  const std::size_t commands = 1 + spec.further_commands.size();
  ControllerContext context{spec.type, spec.period_s, spec.delay_s, p, plant, commands};
  ControllerBuild b = (*factory)(context);
  p.reject_unknown_keys();
  if (!b.controller && !b.analog_c_of_s) {
    throw Error(registry.what() + " '" + spec.type + "': its factory built no controller");
  }
  const std::size_t given = b.controller ? b.controller->command_count() : 1;
  if (given != commands) {
    p.fail(commands > 1 ? "commands" : "type",
           "a '" + spec.type + "' controller gives " + std::to_string(given) +
               (given == 1 ? " command" : " commands") + ", for " + std::to_string(commands) +
               (commands == 1 ? " plant input" : " plant inputs"));
  }
  return b;
}

}  // namespace cosim
