cosim_add_test_runner(cosim_tests_engine
  SOURCES sim_time_test.cpp signal_test.cpp step_metrics_test.cpp simulator_test.cpp exact_stepper_test.cpp cvode_jacobian_test.cpp discrete_simulator_test.cpp discrete_allocation_test.cpp timing_test.cpp tracking_metrics_test.cpp atomic_file_test.cpp complex_text_test.cpp point_file_test.cpp tick_jitter_test.cpp overrun_test.cpp per_task_sensing_test.cpp cascade_test.cpp sample_hold_test.cpp several_commands_test.cpp ../allocation_count.cpp
  LIBS cosim_engine cosim_models cosim_controllers)
