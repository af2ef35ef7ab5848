cosim_add_test_runner(cosim_tests_app
  SOURCES
    ../cosim_command.cpp scenario_text.cpp
    bad_input_test.cpp overrides_test.cpp run_command_test.cpp executable_test.cpp
    interrupt_test.cpp optional_module_test.cpp
    command_line_test.cpp
    analyze_test.cpp compare_command_test.cpp discrete_commands_test.cpp pid_scenario_test.cpp
    plot_test.cpp progress_test.cpp sweep_command_test.cpp figure_checks.cpp analyze_plot_test.cpp report_test.cpp
    resource_limits_test.cpp input_messages_test.cpp events_command_test.cpp overrun_command_test.cpp
    sensor_summary_test.cpp
  LIBS cosim_app PkgConfig::MATIO)
# The exit-status tests run the real command line.
target_compile_definitions(cosim_tests_app PRIVATE COSIM_EXE="$<TARGET_FILE:cosim>")
add_dependencies(cosim_tests_app cosim)
if(COSIM_WITH_MPI)  # mpirun -np 2 cosim sweep against the threaded sweep
  target_sources(cosim_tests_app PRIVATE sweep_mpi_test.cpp)
  target_compile_definitions(cosim_tests_app PRIVATE COSIM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
