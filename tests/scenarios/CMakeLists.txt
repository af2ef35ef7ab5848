# The shipped scenarios through the library alone (assembly + analysis, the comparison
# too), as a program that uses cosim would run them ...
cosim_add_test_runner(cosim_tests_scenarios
  SOURCES all_scenarios_test.cpp antenna_test.cpp antenna_design_test.cpp
  LIBS cosim_analysis)
# ... and through the command's own functions (compare, analyze, run), whose outputs
# these tests read.
if(NOT COSIM_BUILD_APP)
  return()
endif()
cosim_add_test_runner(cosim_tests_scenario_commands
  SOURCES dc_motor_test.cpp discrete_test.cpp
    ../cosim_command.cpp
  LIBS cosim_app)
target_compile_definitions(cosim_tests_scenario_commands PRIVATE COSIM_EXE="$<TARGET_FILE:cosim>")
add_dependencies(cosim_tests_scenario_commands cosim)
