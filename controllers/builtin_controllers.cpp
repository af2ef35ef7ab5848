#include "cosim/controllers/builtin_controllers.hpp"

#include "cosim/controllers/continuous_controller.hpp"
#include "cosim/controllers/deadbeat_controller.hpp"
#include "cosim/controllers/pid_controller.hpp"
#include "cosim/controllers/state_feedback.hpp"
#include "cosim/controllers/transfer_function_controller.hpp"

namespace cosim {

void add_builtin_controllers(ControllerRegistry& registry) {
  registry.add("state_feedback", make_state_feedback);
  registry.add("transfer_function", make_transfer_function_controller);
  registry.add("continuous", make_continuous_controller);
  registry.add("pid", make_pid_controller);
  registry.add("deadbeat", make_deadbeat_controller);
}

}  // namespace cosim
