# Linear-system math: polynomials, transfer functions, state space, discretization, design.
add_library(cosim_lti
  cancel_common_roots.cpp
  damping.cpp
  deadbeat.cpp
  discretization_method.cpp
  discretize_request.cpp
  discretize_state_space.cpp
  difference_equation.cpp
  discrete_response.cpp
  discretize_transfer_function.cpp
  frequency_response.cpp
  modal_response.cpp
  modal_response_format.cpp
  pole_placement.cpp
  polynomial.cpp
  polynomial_division.cpp
  realization.cpp
  residue.cpp
  root_locus.cpp
  stability_margins.cpp
  state_space.cpp
  state_space_response.cpp
  transfer_function.cpp)
target_link_libraries(cosim_lti PUBLIC cosim_options Eigen3::Eigen)
