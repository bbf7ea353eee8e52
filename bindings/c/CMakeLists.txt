# liboffroad_c: the tyre models and the files that make them, behind the C interface of
# offroad_tyre.h. A shared library that holds the layers it needs (built position-independent) and
# exports only the offroad_* functions (exports.map), so that a C program links it alone.
add_library(offroad_c SHARED offroad_tyre.cpp)
target_link_libraries(offroad_c PRIVATE offroad_spec)
target_include_directories(offroad_c PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_options(offroad_c PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
set_target_properties(offroad_c PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)

# The example: a Fy-alpha curve printed as CSV (examples/c/fy_alpha.c), compiled as C.
add_executable(offroad_c_fy_alpha ${PROJECT_SOURCE_DIR}/examples/c/fy_alpha.c)
target_link_libraries(offroad_c_fy_alpha PRIVATE offroad_c m)
set_target_properties(offroad_c_fy_alpha PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
