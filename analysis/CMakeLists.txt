# The loop's linear analysis: loop gain, operating point, frequency-domain specs.
cosim_add_library(analysis
  frequency_specs.cpp
  loop_gain.cpp
  loop_poles.cpp
  operating_point.cpp
  run_metrics.cpp
)
target_link_libraries(cosim_analysis PUBLIC cosim_assembly)
