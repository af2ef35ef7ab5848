add_library(cosim_controllers
  state_feedback.cpp
  transfer_function_controller.cpp
)
target_link_libraries(cosim_controllers PUBLIC cosim_options Eigen3::Eigen nlohmann_json::nlohmann_json)
