cosim_add_test_runner(cosim_tests_scenarios
  SOURCES all_scenarios_test.cpp antenna_test.cpp antenna_design_test.cpp dc_motor_test.cpp
    ../app/temp_dir.cpp
  LIBS cosim_app)
