# libFuzzer harnesses (docs/fuzzing.md): each feeds arbitrary bytes to one reader of user
# input and fails only on what must never happen (a crash, a sanitizer report, a leak, an
# exception other than cosim::Error, a broken round trip). Built with clang, the libraries
# instrumented by COSIM_FUZZ in the top-level CMakeLists.txt; run by scripts/fuzz.sh.
function(cosim_add_fuzzer name)
  add_executable(${name} ${name}.cpp fuzz_input.cpp)
  target_link_libraries(${name} PRIVATE cosim_app)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

cosim_add_fuzzer(fuzz_scenario)
cosim_add_fuzzer(fuzz_signal)
cosim_add_fuzzer(fuzz_set)
cosim_add_fuzzer(fuzz_complex)
cosim_add_fuzzer(fuzz_results)
