cosim_add_test_runner(cosim_tests_controllers
  SOURCES transfer_function_controller_test.cpp state_feedback_test.cpp pid_test.cpp
    observer_feedback_test.cpp
  LIBS cosim_controllers)
