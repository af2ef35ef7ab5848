cmake_minimum_required(VERSION 3.25)
project(cosim VERSION 0.1.0 LANGUAGES CXX)

# One project; each top-level folder is one library target (see docs/library.md).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(COSIM_WERROR "Treat compiler warnings as errors" OFF)
option(COSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Line tables keep stack traces' file:line and build about a third faster than -g (CI uses it).
option(COSIM_LINE_TABLES "Debug information as line tables only (-g1)" OFF)
option(COSIM_BUILD_TESTS "Build the Catch2 tests" ON)
option(COSIM_BUILD_BENCH "Build the benchmarks" ON)
option(COSIM_BUILD_APP "Build the cosim command (OFF: only the libraries)" ON)
option(COSIM_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang; scripts/fuzz.sh)" OFF)
# `mpirun -np N cosim sweep` (docs/sweeps.md): on by default where MPI is installed
# (Debian's libopenmpi-dev).
# Its C API from C++: without the deprecated C++ bindings.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX QUIET)
option(COSIM_WITH_MPI "cosim sweep over MPI ranks (OpenMPI)" ${MPI_CXX_FOUND})

find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# muparser (the `ode` component's expressions) has no CMake package in Debian, only a
# pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET GLOBAL muparser)
include(cmake/cosimArchives.cmake)

# Compile options shared by every cosim target (build tree only: not exported).
add_library(cosim_options INTERFACE)
target_compile_options(cosim_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                               -Wno-sign-conversion)
if(COSIM_WERROR)
  target_compile_options(cosim_options INTERFACE -Werror)
endif()
if(COSIM_LINE_TABLES)
  # Comes after the build type's -g, and the last -g level given wins.
  target_compile_options(cosim_options INTERFACE -g1)
endif()
if(COSIM_SANITIZE)
  target_compile_options(cosim_options INTERFACE -fsanitize=address,undefined
                                                 -fno-sanitize-recover=all -fno-omit-frame-pointer
                                                 # GCC 12 reports false maybe-uninitialized
                                                 # warnings in <functional> under ASan.
                                                 -Wno-maybe-uninitialized)
  target_link_options(cosim_options INTERFACE -fsanitize=address,undefined)
endif()
if(COSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "COSIM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer in every library, with the sanitizers that turn a memory or
  # arithmetic error into a crash it reports.
  target_compile_options(cosim_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                 -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(cosim_options INTERFACE -fsanitize=address,undefined)
endif()

# cosim_add_library(NAME SOURCES...): the library cosim_NAME (alias cosim::NAME) of one
# layer folder. Its public headers are include/cosim/NAME/; a folder includes only headers
# of the layers below it (docs/library.md).
function(cosim_add_library name)
  add_library(cosim_${name} ${ARGN})
  add_library(cosim::${name} ALIAS cosim_${name})
  target_include_directories(cosim_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_link_libraries(cosim_${name} PRIVATE $<BUILD_INTERFACE:cosim_options>)
  # C++20 is part of the interface: a program using the installed package gets it too.
  target_compile_features(cosim_${name} PUBLIC cxx_std_20)
  # Installed and exported as cosim::NAME (cmake/cosimPackage.cmake).
  set_target_properties(cosim_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY COSIM_LIBRARIES cosim_${name})
endfunction()

add_subdirectory(core)
add_subdirectory(lti)
add_subdirectory(engine)
add_subdirectory(models)
add_subdirectory(controllers)
add_subdirectory(assembly)
add_subdirectory(analysis)
include(cmake/cosimPackage.cmake)
if(COSIM_BUILD_APP)
  add_subdirectory(app)
endif()

if(COSIM_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()
if(COSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(COSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
