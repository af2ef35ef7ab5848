cosim_add_test_runner(cosim_tests_lti
  SOURCES polynomial_test.cpp transfer_function_test.cpp state_space_test.cpp
  LIBS cosim_lti nlohmann_json::nlohmann_json)
