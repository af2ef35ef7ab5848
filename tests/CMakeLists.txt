# One Catch2 runner per source folder; the scenario tests run the files under scenarios/.
add_library(cosim_test_main STATIC test_main.cpp temp_dir.cpp)
target_include_directories(cosim_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cosim_test_main PUBLIC Catch2::Catch2 cosim_options)
target_compile_definitions(cosim_test_main PUBLIC
  COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  COSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# cosim_add_test_runner(NAME SOURCES... LIBS ...)
function(cosim_add_test_runner name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE cosim_test_main ${ARG_LIBS})
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()

add_subdirectory(lti)
add_subdirectory(engine)
add_subdirectory(models)
add_subdirectory(controllers)
add_subdirectory(assembly)
add_subdirectory(analysis)
add_subdirectory(scenarios)
if(COSIM_BUILD_APP)  # these run the cosim command (and the app ones link cosim_app)
  add_subdirectory(app)
  add_subdirectory(plugin)
endif()
