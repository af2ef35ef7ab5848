# A program built against the installed cosim package, nothing of the source tree:
# scripts/check_install.sh configures it with only CMAKE_PREFIX_PATH set to the prefix.
cmake_minimum_required(VERSION 3.25)
project(cosim_install_consumer LANGUAGES CXX)

find_package(cosim REQUIRED)
message(STATUS "cosim ${cosim_VERSION} from ${cosim_DIR}")

# No CMAKE_CXX_STANDARD here: the cosim targets bring C++20 with them.
add_executable(install_consumer main.cpp)
target_link_libraries(install_consumer PRIVATE cosim::cosim)
target_compile_options(install_consumer PRIVATE -Wall -Wextra -Werror)
# The version the package's cosimConfigVersion.cmake reports, to check the header against.
target_compile_definitions(install_consumer PRIVATE COSIM_PACKAGE_VERSION="${cosim_VERSION}")
