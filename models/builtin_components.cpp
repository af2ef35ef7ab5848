#include "cosim/models/builtin_components.hpp"

#include "cosim/models/converter.hpp"
#include "cosim/models/dc_motor.hpp"
#include "cosim/models/linear_components.hpp"
#include "cosim/models/nonlinear_blocks.hpp"
#include "cosim/models/ode_component.hpp"
#include "cosim/models/rotor.hpp"

namespace cosim {

void add_builtin_components(ComponentRegistry& registry) {
  registry.add("backlash", make_backlash);
  registry.add("converter", make_converter);
  registry.add("dc_motor", make_dc_motor);
  registry.add("dead_zone", make_dead_zone);
  registry.add("ode", make_ode_component);
  registry.add("quantizer", make_quantizer);
  registry.add("rate_limiter", make_rate_limiter);
  registry.add("relay", make_relay);
  registry.add("rotor", make_rotor);
  registry.add("saturation", make_saturation);
  registry.add("state_space", make_state_space_component);
  registry.add("transfer_function", make_transfer_function_component);
  registry.add("zpk", make_zpk_component);
}

}  // namespace cosim
