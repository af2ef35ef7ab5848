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
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the scenario file
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET GLOBAL matio)
target_include_directories(cosim_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cosim_app PUBLIC cosim_analysis cosim_options Threads::Threads
                      PRIVATE PkgConfig::MATIO OpenSSL::Crypto)

if(COSIM_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(cosim_app PRIVATE mpi_ranks.cpp)
  target_link_libraries(cosim_app PUBLIC MPI::MPI_CXX)
  target_compile_definitions(cosim_app PUBLIC COSIM_WITH_MPI)
endif()

add_executable(cosim main.cpp)
target_link_libraries(cosim PRIVATE cosim_app CLI11::CLI11)
