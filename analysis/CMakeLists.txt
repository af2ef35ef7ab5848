# The loop's linear analysis (loop gain, operating point, frequency-domain specs, the
# discrete plant's closed forms) and a finished run's metrics and verdicts.
cosim_add_library(analysis
  discrete_analysis.cpp
  frequency_specs.cpp
  loop_analysis.cpp
  loop_bode.cpp
  loop_gain.cpp
  loop_poles.cpp
  operating_point.cpp
  run_metrics.cpp
)
target_link_libraries(cosim_analysis PUBLIC cosim_assembly)
