# Linear-system math: polynomials, transfer functions, state space, discretization, design.
add_library(cosim_lti
  polynomial.cpp
  transfer_function.cpp
  state_space.cpp)
target_link_libraries(cosim_lti PUBLIC cosim_options Eigen3::Eigen)
