# Plant components: converter, DC motor, rotor, sensor, linear blocks (transfer function,
# zpk, state space), the user-written ODE, nonlinear blocks (saturation, dead zone,
# quantizer, relay, rate limiter, backlash).
cosim_add_library(models
  builtin_components.cpp
  converter.cpp
  corner_block.cpp
  dc_motor.cpp
  lagged_corner_block.cpp
  linear_components.cpp
  ode_component.cpp
  ode_expression.cpp
  lti_component.cpp
  quantizer_block.cpp
  relay.cpp
  builtin_units.cpp
  rotor.cpp
  sensor.cpp
)
target_link_libraries(cosim_models PUBLIC cosim_engine)
# muparser is read in one place (models/ode_expression.cpp), behind an internal header.
target_include_directories(cosim_models PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(cosim_models PRIVATE PkgConfig::MUPARSER)
