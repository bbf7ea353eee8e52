# scenarios/: the top layer. Loading with units, parameter files, the command line, plots.
add_library(offroad_scenarios STATIC
  units.cpp
  yaml_reader.cpp
  parameter_files.cpp
  tractor_file.cpp
  value_list.cpp
  output_file.cpp
  interrupt.cpp
  gnuplot.cpp
  tyre_table.cpp
  tyre_plots.cpp
  tyre_profile.cpp
  tyre_command.cpp
  timeline.cpp
  drivers.cpp
  course.cpp
  scenario_file.cpp
  runner.cpp
  run_plots.cpp
  run_command.cpp
  study.cpp
  study_command.cpp
  steady_pull.cpp
  validation.cpp
  validation_report.cpp
  validate_command.cpp
)
target_include_directories(offroad_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(offroad_scenarios PUBLIC offroad_render offroad_vehicle offroad_sim offroad_tyre yaml-cpp)
target_compile_definitions(offroad_scenarios PRIVATE OFFROAD_DEFAULT_DATA_DIR="${OFFROAD_DATA_DIR}")

add_executable(offroad cli/offroad.cpp)
target_link_libraries(offroad PRIVATE offroad_scenarios CLI11::CLI11)
