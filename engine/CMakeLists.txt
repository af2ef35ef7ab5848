# The runtime: signals, components and plant assembly, ports, CVODE, the simulation loop,
# observers and step metrics.
cosim_add_library(engine
  atomic_file.cpp
  band_metrics.cpp
  csv_trace_writer.cpp
  cvode_integrator.cpp
  difference_linearization.cpp
  discrete_plant.cpp
  discrete_plant_task.cpp
  exact_stepper.cpp
  loop_points.cpp
  memory_log.cpp
  output_points.cpp
  plant.cpp
  point_file.cpp
  signal.cpp
  signal_samples.cpp
  sim_time.cpp
  tick_jitter.cpp
  execution_time.cpp
  simulator.cpp
  step_metrics.cpp
  tracking_metrics.cpp
)
target_link_libraries(cosim_engine PUBLIC cosim_core cosim_lti Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE SUNDIALS::cvode_static)  # the archive: cmake/cosimArchives.cmake says why
