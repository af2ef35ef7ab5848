# Discrete controllers and their design methods.
cosim_add_library(controllers
  builtin_controllers.cpp
  continuous_controller.cpp
  deadbeat_controller.cpp
  design_plant.cpp
  discretize_key.cpp
  observer_feedback.cpp
  pid_controller.cpp
  state_feedback.cpp
  state_samplers.cpp
  transfer_function_controller.cpp
)
target_link_libraries(cosim_controllers PUBLIC cosim_engine cosim_lti)
