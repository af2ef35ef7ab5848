cosim_add_test_runner(cosim_tests_assembly
  SOURCES signal_parser_test.cpp parameters_test.cpp registry_test.cpp ../app/temp_dir.cpp
  LIBS cosim_assembly)
