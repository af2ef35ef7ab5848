cosim_add_test_runner(cosim_tests_assembly
  SOURCES signal_parser_test.cpp parameters_test.cpp registry_test.cpp sweep_section_test.cpp
    task_timing_spec_test.cpp
  LIBS cosim_assembly)
