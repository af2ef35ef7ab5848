# Plant components: converter, DC motor, rotor, sensor, linear block.
cosim_add_library(models
  builtin_components.cpp
  converter.cpp
  dc_motor.cpp
  lti_component.cpp
  rotor.cpp
  sensor.cpp
)
target_link_libraries(cosim_models PUBLIC cosim_engine)
