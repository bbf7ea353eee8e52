find_package(benchmark REQUIRED)
file(GLOB TYRE_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_tyre*.cpp)
add_executable(bench_tyre ${TYRE_BENCHES})
target_link_libraries(bench_tyre PRIVATE offroad_tyre benchmark::benchmark_main)
