# cosim as a library: a program with its own controller and component types, built against
# the INSTALLED package only (find_package, cosim::cosim), nothing of the source tree:
#   cmake -S examples/custom_controller -B build-example -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-example && build-example/custom_controller
cmake_minimum_required(VERSION 3.25)
project(cosim_custom_controller LANGUAGES CXX)

find_package(cosim 0.1 REQUIRED)
message(STATUS "cosim ${cosim_VERSION} from ${cosim_DIR}")

# No CMAKE_CXX_STANDARD: cosim::cosim brings C++20.
add_executable(custom_controller main.cpp)
target_link_libraries(custom_controller PRIVATE cosim::cosim)
target_compile_options(custom_controller PRIVATE -Wall -Wextra -Werror)
# The scenario files it runs by default, the ones next to this file.
target_compile_definitions(custom_controller
                           PRIVATE COSIM_EXAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
