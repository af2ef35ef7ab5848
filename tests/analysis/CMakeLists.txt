cosim_add_test_runner(cosim_tests_analysis
  SOURCES cascade_loop_gains_test.cpp compare_variants_test.cpp counter_random_test.cpp
    final_value_test.cpp sweep_statistics_test.cpp
  LIBS cosim_analysis)
