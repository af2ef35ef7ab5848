add_library(cosim_app
  analysis_json.cpp
  analysis_text.cpp
  analyze_command.cpp
  analyze_figures.cpp
  analyze_scripts.cpp
  commands.cpp
  compare_command.cpp
  compare_script.cpp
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
# The scenario file's SHA-256: nettle, a fraction of OpenSSL's start-up cost.
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
target_include_directories(cosim_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cosim_app PUBLIC cosim_analysis cosim_options Threads::Threads
                      PRIVATE PkgConfig::NETTLE ${CMAKE_DL_LIBS})

# The optional dependencies' modules (optional_module.hpp), next to the command.
add_library(cosim_mat MODULE modules/mat_module.cpp)
target_include_directories(cosim_mat PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(cosim_mat PRIVATE PkgConfig::MATIO cosim_options)
set_target_properties(cosim_mat PROPERTIES PREFIX lib CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(cosim_app PRIVATE COSIM_MAT_MODULE="$<TARGET_FILE:cosim_mat>")
add_dependencies(cosim_app cosim_mat)

if(COSIM_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(cosim_app PRIVATE mpi_ranks.cpp)
  add_library(cosim_mpi MODULE modules/mpi_module.cpp)
  target_include_directories(cosim_mpi PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(cosim_mpi PRIVATE MPI::MPI_CXX cosim_options)
  set_target_properties(cosim_mpi PROPERTIES PREFIX lib CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  target_compile_definitions(cosim_app PRIVATE COSIM_MPI_MODULE="$<TARGET_FILE:cosim_mpi>")
  add_dependencies(cosim_app cosim_mpi)
  target_compile_definitions(cosim_app PUBLIC COSIM_WITH_MPI)
endif()

add_executable(cosim main.cpp)
target_link_libraries(cosim PRIVATE cosim_app CLI11::CLI11)
