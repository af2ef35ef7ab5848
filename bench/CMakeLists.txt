# The antenna loop through the exact recursion, CVODE called directly, and the engine
# (see bench/README.md). SUNDIALS is linked directly for the CVODE baseline.
add_executable(cosim_bench_antenna_loop antenna_loop_bench.cpp)
target_link_libraries(cosim_bench_antenna_loop
  PRIVATE cosim_engine cosim_models cosim_controllers cosim_options SUNDIALS::cvode_static)
target_include_directories(cosim_bench_antenna_loop PRIVATE ${PROJECT_SOURCE_DIR})

# The DC motor speed loop through CVODE called directly and the engine, logging per tick and
# at 10 and 100 points per tick (bench/README.md).
add_executable(cosim_bench_dc_motor_loop dc_motor_loop_bench.cpp)
target_link_libraries(cosim_bench_dc_motor_loop
  PRIVATE cosim_engine cosim_models cosim_controllers cosim_options SUNDIALS::cvode_static)
target_include_directories(cosim_bench_dc_motor_loop PRIVATE ${PROJECT_SOURCE_DIR})

# What a sweep costs per run over the run itself, on 1 and 2 workers (bench/README.md).
add_executable(cosim_bench_sweep sweep_bench.cpp)
target_link_libraries(cosim_bench_sweep PRIVATE cosim_analysis cosim_options)
target_include_directories(cosim_bench_sweep PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cosim_bench_sweep PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Peak memory of `cosim run` at 10^5, 10^6 and 10^7 samples, with and without a trace
# (bench/README.md): the command in a child process, its ru_maxrss.
add_executable(cosim_bench_memory memory_bench.cpp)
add_dependencies(cosim_bench_memory cosim)
target_compile_definitions(cosim_bench_memory PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  COSIM_BINARY="$<TARGET_FILE:cosim>")

# A plant written as an `ode` (muparser expressions) against the same plant as compiled
# components, in the DC motor's digital speed loop (bench/README.md).
add_executable(cosim_bench_ode_plant ode_plant_bench.cpp)
target_link_libraries(cosim_bench_ode_plant PRIVATE cosim_assembly cosim_options)
target_include_directories(cosim_bench_ode_plant PRIVATE ${PROJECT_SOURCE_DIR})

# What starting `cosim` costs against a trivial program (bench/README.md).
if(TARGET cosim)
  add_executable(cosim_bench_trivial_program trivial_program.cpp)
  add_executable(cosim_bench_cxx_runtime_program cxx_runtime_program.cpp)
  add_executable(cosim_bench_startup startup_bench.cpp)
  target_link_libraries(cosim_bench_startup PRIVATE cosim_options)
  target_include_directories(cosim_bench_startup PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(cosim_bench_startup PRIVATE
    COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" COSIM_EXE="$<TARGET_FILE:cosim>"
    COSIM_TRIVIAL_PROGRAM="$<TARGET_FILE:cosim_bench_trivial_program>"
    COSIM_CXX_RUNTIME_PROGRAM="$<TARGET_FILE:cosim_bench_cxx_runtime_program>")
  add_dependencies(cosim_bench_startup cosim cosim_bench_trivial_program
    cosim_bench_cxx_runtime_program)
endif()
