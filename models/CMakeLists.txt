# Plant components: converter, DC motor, rotor, sensor, linear blocks (transfer function,
# zpk, state space).
cosim_add_library(models
  builtin_components.cpp
  converter.cpp
  dc_motor.cpp
  linear_components.cpp
  lti_component.cpp
  builtin_units.cpp
  rotor.cpp
  sensor.cpp
)
target_link_libraries(cosim_models PUBLIC cosim_engine)
