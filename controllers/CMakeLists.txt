# Discrete controllers and their design methods.
cosim_add_library(controllers
  loop_poles.cpp
  pid_controller.cpp
  plant_model.cpp
  state_feedback.cpp
  state_feedback_design.cpp
  transfer_function_controller.cpp
)
target_link_libraries(cosim_controllers PUBLIC cosim_engine cosim_lti)
