add_library(cosim_engine
  atomic_file.cpp
  cvode_integrator.cpp
  memory_log.cpp
  plant.cpp
  signal.cpp
  sim_time.cpp
  simulator.cpp
  step_metrics.cpp
)
target_link_libraries(cosim_engine
  PUBLIC cosim_options Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE SUNDIALS::cvode_shared)
