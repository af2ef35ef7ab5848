# The antenna loop through the exact recursion, CVODE called directly, and the engine
# (see bench/README.md). SUNDIALS is linked directly for the CVODE baseline.
add_executable(cosim_bench_antenna_loop antenna_loop_bench.cpp)
target_link_libraries(cosim_bench_antenna_loop
  PRIVATE cosim_engine cosim_models cosim_controllers cosim_options SUNDIALS::cvode_shared)
