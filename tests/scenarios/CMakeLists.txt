# The shipped scenarios through the library alone (assembly + analysis, the comparison
# too), as a program that uses cosim would run them; what the command line prints and
# writes for them is checked in tests/app.
cosim_add_test_runner(cosim_tests_scenarios
  SOURCES all_scenarios_test.cpp antenna_test.cpp antenna_design_test.cpp dc_motor_test.cpp
    dc_motor_cascade_test.cpp hold_scenario_test.cpp named_sensor_test.cpp trace_columns_test.cpp overrun_scenario_test.cpp two_zone_test.cpp
    sensor_filter_test.cpp sensor_tick_test.cpp two_zone_state_feedback_test.cpp two_zone_observer_test.cpp lifted_timing_test.cpp
    discrete_test.cpp events_test.cpp exact_path_test.cpp generic_test.cpp hidden_mode_test.cpp log_period_test.cpp
    pendulum_test.cpp
  LIBS cosim_analysis)
