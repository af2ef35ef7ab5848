cosim_add_test_runner(cosim_tests_scenarios
  SOURCES all_scenarios_test.cpp antenna_test.cpp antenna_design_test.cpp dc_motor_test.cpp discrete_test.cpp
    ../app/temp_dir.cpp
  LIBS cosim_app)
target_compile_definitions(cosim_tests_scenarios PRIVATE COSIM_EXE="$<TARGET_FILE:cosim>")
add_dependencies(cosim_tests_scenarios cosim)
