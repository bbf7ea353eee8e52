find_package(benchmark REQUIRED)
file(GLOB TYRE_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_tyre*.cpp)
add_executable(bench_tyre ${TYRE_BENCHES})
# The Table 4.1 tyre and soil come from the shipped files (tests/support/shipped.h).
target_link_libraries(bench_tyre PRIVATE offroad_tyre offroad_scenarios benchmark::benchmark_main)

# The vehicle run benchmark (real-time factor per tyre model; the terrain memory's read and write per
# wheel per step; the tractor with a trailer against it alone); reads the shipped tractor and trailer files.
add_executable(bench_vehicle bench_vehicle.cpp bench_soil_memory.cpp bench_trailer.cpp)
target_link_libraries(bench_vehicle PRIVATE offroad_vehicle offroad_scenarios benchmark::benchmark_main)

add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE offroad_scenarios benchmark::benchmark_main)
target_compile_definitions(bench_render PRIVATE OFFROAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Cases per minute of a small sweep on 1 and 2 threads (scenarios/study.h); reads the shipped scenario.
add_executable(bench_study bench_study.cpp)
target_link_libraries(bench_study PRIVATE offroad_scenarios benchmark::benchmark_main)
target_compile_definitions(bench_study PRIVATE OFFROAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The C interface's overhead per call over the C++ call (bindings/c).
add_executable(bench_c_api bench_c_api.cpp)
target_link_libraries(bench_c_api PRIVATE offroad_c offroad_scenarios benchmark::benchmark_main)
