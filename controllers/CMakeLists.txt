add_library(cosim_controllers
  controller_factory.cpp
  state_feedback.cpp
  transfer_function_controller.cpp
)
target_link_libraries(cosim_controllers PUBLIC cosim_engine)
