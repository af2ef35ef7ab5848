# The floor: errors, the scenario parameter accessor, text and vector helpers.
cosim_add_library(core
  complex_text.cpp
  parameter_map.cpp
  text.cpp
)
target_link_libraries(cosim_core PUBLIC Eigen3::Eigen yaml-cpp)
