# The linear components' tests build them from scenario text (file, line and key in
# their errors), through the assembly.
cosim_add_test_runner(cosim_tests_models
  SOURCES antenna_plant_test.cpp end_stop_test.cpp linear_components_test.cpp
          mode_runs.cpp nonlinear_blocks_test.cpp ode_component_test.cpp
          plant_scenarios.cpp sensor_test.cpp ../allocation_count.cpp
  LIBS cosim_models cosim_assembly cosim_analysis)
