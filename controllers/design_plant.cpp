#include "cosim/controllers/controller_registry.hpp"

namespace cosim {

const ControlledPlant& ControllerContext::design_plant() const {
  if (!plant.not_acted_on.empty()) {
    parameters.fail_here("a '" + type +
                         "' design needs the plant it acts on: " + plant.not_acted_on);
  }
  return plant;
}

}  // namespace cosim
