add_library(cosim_app
  analyze_command.cpp
  commands.cpp
  scenario_run.cpp
  summary.cpp
)
target_link_libraries(cosim_app PUBLIC cosim_engine cosim_models cosim_controllers)

add_executable(cosim main.cpp)
target_link_libraries(cosim PRIVATE cosim_app CLI11::CLI11)
