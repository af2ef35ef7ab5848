cosim_add_test_runner(cosim_tests_models
  SOURCES antenna_plant_test.cpp sensor_test.cpp
  LIBS cosim_models)
