# Plugins built as a plugin author builds them: MODULE libraries that include only
# cosim/plugin.h (and cosim/plugin_adapter.hpp) and link nothing of cosim.
add_library(cosim_test_plugins MODULE test_plugins.cpp)
set_target_properties(cosim_test_plugins PROPERTIES CXX_STANDARD 17)
target_include_directories(cosim_test_plugins PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(cosim_test_plugins PRIVATE cosim_options nlohmann_json::nlohmann_json)

# A plugin built for another ABI version, in C: plugin.h is C99 too.
enable_language(C)
add_library(cosim_test_future_abi_plugin MODULE future_abi_plugin.c)
set_target_properties(cosim_test_future_abi_plugin PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_include_directories(cosim_test_future_abi_plugin PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(cosim_test_future_abi_plugin PRIVATE cosim_options)

cosim_add_test_runner(cosim_tests_plugin
  SOURCES plugin_controller_test.cpp plugin_component_test.cpp plugin_errors_test.cpp
    plugin_executable_test.cpp plugin_scenario.cpp ../cosim_command.cpp ../app/scenario_text.cpp
  LIBS cosim_assembly)
target_compile_definitions(cosim_tests_plugin PRIVATE
  COSIM_TEST_PLUGIN="$<TARGET_FILE:cosim_test_plugins>"
  COSIM_TEST_FUTURE_ABI_PLUGIN="$<TARGET_FILE:cosim_test_future_abi_plugin>"
  COSIM_EXE="$<TARGET_FILE:cosim>")
add_dependencies(cosim_tests_plugin cosim_test_plugins cosim_test_future_abi_plugin cosim)
