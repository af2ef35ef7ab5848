# Scenario files parsed into typed specs and assembled into a runnable simulation.
cosim_add_library(assembly
  component_factory.cpp
  continuous_controller.cpp
  controller_factory.cpp
  discrete_plant_spec.cpp
  discrete_scenario.cpp
  scenario.cpp
  scenario_overrides.cpp
  scenario_run.cpp
  signal_parser.cpp
)
target_link_libraries(cosim_assembly PUBLIC cosim_models cosim_controllers)
