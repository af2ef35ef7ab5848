#include "cosim/models/builtin_components.hpp"

#include "cosim/models/converter.hpp"
#include "cosim/models/dc_motor.hpp"
#include "cosim/models/rotor.hpp"

namespace cosim {

void add_builtin_components(ComponentRegistry& registry) {
  registry.add("converter", make_converter);
  registry.add("dc_motor", make_dc_motor);
  registry.add("rotor", make_rotor);
}

}  // namespace cosim
