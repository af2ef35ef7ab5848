# Scenario files parsed into typed specs and assembled into a runnable simulation.
cosim_add_library(assembly
  component_factory.cpp
  controller_factory.cpp
  controller_section.cpp
  discrete_plant_spec.cpp
  discrete_scenario.cpp
  plant_model.cpp
  plugin_component.cpp
  plugin_controller.cpp
  plugin_entry.cpp
  plugin_parameters.cpp
  registries.cpp
  scenario.cpp
  scenario_overrides.cpp
  scenario_run.cpp
  scenario_time.cpp
  sensor_section.cpp
  task_timing_spec.cpp
  signal_parser.cpp
  sweep_plan.cpp
  sweep_section.cpp
  yaml_document.cpp
)
target_link_libraries(cosim_assembly PUBLIC cosim_models cosim_controllers)
# yaml-cpp is read in one place (assembly/yaml_document.cpp), behind an internal header.
target_include_directories(cosim_assembly PRIVATE ${PROJECT_SOURCE_DIR})
# Its headers from yaml-cpp's package, its code from the archive (cmake/cosimArchives.cmake).
target_include_directories(cosim_assembly PRIVATE
                           $<BUILD_INTERFACE:$<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>>)
target_link_libraries(cosim_assembly PRIVATE cosim_archive::yaml-cpp)
# Plugins are opened with dlopen (assembly/plugin_entry.cpp).
target_link_libraries(cosim_assembly PRIVATE ${CMAKE_DL_LIBS})
