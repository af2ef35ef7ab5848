# Linear-system math: polynomials, transfer functions, state space, discretization, design.
cosim_add_library(lti
  cancel_common_roots.cpp
  damping.cpp
  deadbeat.cpp
  difference_equation.cpp
  discrete_response.cpp
  discretization_method.cpp
  discretize_request.cpp
  discretize_state_space.cpp
  discretize_transfer_function.cpp
  frequency_response.cpp
  modal_response.cpp
  modal_response_format.cpp
  parameter_roots.cpp
  pole_placement.cpp
  polynomial.cpp
  polynomial_division.cpp
  realization.cpp
  residue.cpp
  root_locus.cpp
  stability_margins.cpp
  state_space.cpp
  state_space_response.cpp
  transfer_function.cpp
)
target_link_libraries(cosim_lti PUBLIC cosim_core Eigen3::Eigen)
