# The floor: errors, scenario parameters (a plain tree and its reader), registries by name,
# text and vector helpers.
cosim_add_library(core
  complex_text.cpp
  name_suggestion.cpp
  parameter_map.cpp
  parameter_matrix.cpp
  parameter_node.cpp
  resource_limits.cpp
  text.cpp
)
target_link_libraries(cosim_core PUBLIC Eigen3::Eigen)
