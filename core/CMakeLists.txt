# The floor: errors, scenario parameters (a plain tree and its reader), registries by name,
# text and vector helpers.
cosim_add_library(core
  complex_text.cpp
  counter_random.cpp
  name_suggestion.cpp
  normal_distribution.cpp
  parameter_map.cpp
  parameter_matrix.cpp
  parameter_node.cpp
  resource_limits.cpp
  stop_request.cpp
  text.cpp
)
target_link_libraries(cosim_core PUBLIC Eigen3::Eigen)
