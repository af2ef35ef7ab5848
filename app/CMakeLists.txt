add_library(cosim_app
  analysis_json.cpp
  analysis_text.cpp
  analyze_command.cpp
  analyze_figures.cpp
  analyze_scripts.cpp
  analyze_views.cpp
  commands.cpp
  compare_command.cpp
  compare_script.cpp
  controller_text.cpp
  csv_fields.cpp
  lti_json.cpp
  lti_text.cpp
  gnuplot_script.cpp
  mat_results.cpp
  metric_units.cpp
  optional_module.cpp
  plot_command.cpp
  plot_data.cpp
  plant_report.cpp
  plot_scripts.cpp
  progress.cpp
  provenance.cpp
  report.cpp
  report_tables.cpp
  results_folder.cpp
  run_output.cpp
  scenario_warnings.cpp
  summary.cpp
  sweep_command.cpp
  sweep_json.cpp
  sweep_merge.cpp
  sweep_partial.cpp
  sweep_results.cpp
  sweep_script.cpp
  sweep_table.cpp
)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET GLOBAL matio)
# The scenario file's SHA-256: nettle, a fraction of OpenSSL's start-up cost, its headers
# found by pkg-config, its code from the archive (cmake/cosimArchives.cmake).
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
cosim_import_archive(cosim_archive::nettle libnettle.a)
target_include_directories(cosim_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cosim_app PUBLIC cosim_analysis cosim_options Threads::Threads
                      PRIVATE cosim_archive::nettle ${CMAKE_DL_LIBS})
target_include_directories(cosim_app PRIVATE ${NETTLE_INCLUDE_DIRS})

# cosim_add_module(NAME SOURCE DEFINE LIBS...): an optional dependency's module, libNAME.so
# next to the command (optional_module.hpp), its path in cosim_app's DEFINE.
function(cosim_add_module name source define)
  add_library(${name} MODULE ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} cosim_options)
  set_target_properties(${name} PROPERTIES PREFIX lib CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  target_compile_definitions(cosim_app PRIVATE ${define}="$<TARGET_FILE:${name}>")
  add_dependencies(cosim_app ${name})
endfunction()

cosim_add_module(cosim_mat modules/mat_module.cpp COSIM_MAT_MODULE PkgConfig::MATIO)

if(COSIM_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(cosim_app PRIVATE mpi_ranks.cpp)
  cosim_add_module(cosim_mpi modules/mpi_module.cpp COSIM_MPI_MODULE MPI::MPI_CXX)
  target_compile_definitions(cosim_app PUBLIC COSIM_WITH_MPI)
endif()

add_executable(cosim main.cpp)
target_link_libraries(cosim PRIVATE cosim_app CLI11::CLI11)
# The C++ runtime linked into the command: loading and binding libstdc++.so costs every
# start-up about 0.6 ms, a third of `cosim --help` (bench/README.md). Safe because nothing
# C++ crosses into what the command loads: its modules, muparser's and plugins have C
# interfaces. Not under the sanitizers, whose runtimes intercept the shared one.
if(NOT COSIM_SANITIZE AND NOT COSIM_FUZZ)
  target_link_options(cosim PRIVATE -static-libstdc++ -static-libgcc)
endif()
