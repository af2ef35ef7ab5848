# The loop's linear analysis (loop gain, operating point, frequency-domain specs, the
# discrete plant's closed forms), a finished run's metrics and verdicts, and the comparison
# of a scenario's variants, the runs of a sweep and their statistics.
cosim_add_library(analysis
  cascade_loop_gains.cpp
  comparison.cpp
  discrete_analysis.cpp
  final_value.cpp
  frequency_specs.cpp
  lifted_loop.cpp
  loop_analysis.cpp
  loop_bode.cpp
  loop_gain.cpp
  loop_poles.cpp
  multirate_poles.cpp
  operating_point.cpp
  run_metrics.cpp
  stability.cpp
  steady_state.cpp
  sweep.cpp
  sweep_statistics.cpp
  work_queue.cpp
)
find_package(Threads REQUIRED)  # the work queue runs compare variants and sweep runs on threads
target_link_libraries(cosim_analysis PUBLIC cosim_assembly PRIVATE Threads::Threads)
# Its private headers (analysis/lifted_loop.hpp) are included by their path from the root.
target_include_directories(cosim_analysis PRIVATE ${PROJECT_SOURCE_DIR})
