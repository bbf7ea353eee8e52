# scenarios/: the top layer, in four libraries with one-way dependencies (docs/architecture.md):
#   io        format plumbing: units, strict YAML, value lists, checked output files, signals, gnuplot
#   spec      the file specs and their compiler: soil, tyre, tractor, trailer, scenario and study files
#   run       the run loop, its observers, drivers, studies' case runner, the steady pull
#   commands  the offroad commands and their plots, the validation claims and report
# The shipped YAML (soils/, tyres/, tractors/, studies/ and the scenarios) stays here, where users look.
add_library(offroad_io STATIC
  io/units.cpp
  io/input_error.cpp
  io/yaml_reader.cpp
  io/value_list.cpp
  io/csv.cpp
  io/output_file.cpp
  io/interrupt.cpp
  io/gnuplot.cpp
  io/sha256.cpp
  io/yaml_writer.cpp
  io/version.cpp
)
target_include_directories(offroad_io PUBLIC ${PROJECT_SOURCE_DIR})
# The program version (git describe) into a generated header at every build: provenance records it.
set(OFFROAD_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/offroad_version.h)
add_custom_target(offroad_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${OFFROAD_VERSION_HEADER}
          -DFALLBACK=${PROJECT_VERSION}-unknown -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${OFFROAD_VERSION_HEADER}
  COMMENT "offroad version")
add_dependencies(offroad_io offroad_version_header)
target_include_directories(offroad_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(offroad_io PUBLIC offroad_render yaml-cpp)

add_library(offroad_spec STATIC
  spec/parameter_files.cpp
  spec/tractor_file.cpp
  spec/trailer_file.cpp
  spec/implement_file.cpp
  spec/timeline.cpp
  spec/course.cpp
  spec/scenario_file.cpp
  spec/compiled_scenario.cpp
  spec/study_file.cpp
  spec/key_tables.cpp
  spec/provenance.cpp
  spec/scenario_dump.cpp
)
target_link_libraries(offroad_spec PUBLIC offroad_io offroad_vehicle offroad_sim offroad_tyre)
target_compile_definitions(offroad_spec PRIVATE OFFROAD_DEFAULT_DATA_DIR="${OFFROAD_DATA_DIR}")

add_library(offroad_run STATIC
  run/drivers.cpp
  run/run_loop.cpp
  run/metrics.cpp
  run/passes.cpp
  run/soil_state_outputs.cpp
  run/run_events.cpp
  run/stop_rules.cpp
  run/tilt_table.cpp
  run/outputs.cpp
  run/video.cpp
  run/runner.cpp
  run/study_run.cpp
  run/steady_pull.cpp
)
target_link_libraries(offroad_run PUBLIC offroad_spec offroad_render)

add_library(offroad_commands STATIC
  commands/tyre_table.cpp
  commands/tyre_plots.cpp
  commands/tyre_profile.cpp
  commands/tyre_command.cpp
  commands/run_plots.cpp
  commands/run_command.cpp
  commands/study_plots.cpp
  commands/study_command.cpp
  commands/validation.cpp
  commands/validation_report.cpp
  commands/validate_command.cpp
)
target_link_libraries(offroad_commands PUBLIC offroad_run)

# Everything of the top layer, for the tests and the command.
add_library(offroad_scenarios INTERFACE)
target_link_libraries(offroad_scenarios INTERFACE offroad_commands)

add_executable(offroad cli/offroad.cpp)
target_link_libraries(offroad PRIVATE offroad_commands CLI11::CLI11)

# Rewrites the key tables of docs/scenarios.md from the field lists (scenarios/spec/key_tables.h).
add_executable(offroad-key-tables cli/key_tables.cpp)
target_link_libraries(offroad-key-tables PRIVATE offroad_spec)
