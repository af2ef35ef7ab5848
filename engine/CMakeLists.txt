add_library(cosim_engine
  atomic_file.cpp
  band_metrics.cpp
  complex_text.cpp
  cvode_integrator.cpp
  discrete_loop.cpp
  discrete_plant.cpp
  discrete_plant_spec.cpp
  memory_log.cpp
  plant.cpp
  scenario.cpp
  scenario_overrides.cpp
  signal_parser.cpp
  signal.cpp
  sim_time.cpp
  simulator.cpp
  step_metrics.cpp
  tracking_metrics.cpp
  yaml_map.cpp
  csv_trace_writer.cpp
)
target_link_libraries(cosim_engine
  PUBLIC cosim_options Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE SUNDIALS::cvode_shared)
