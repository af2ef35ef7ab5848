add_library(cosim_models
  component_factory.cpp
  converter.cpp
  dc_motor.cpp
  lti_component.cpp
  rotor.cpp
  sensor.cpp
)
target_link_libraries(cosim_models PUBLIC cosim_engine)
