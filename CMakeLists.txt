cmake_minimum_required(VERSION 3.25)
project(offroad VERSION 0.1.0 LANGUAGES C CXX)

# Layers (see docs/architecture.md): tyre <- sim <- vehicle <- render <- scenarios <- bindings.
# Each folder is one library target; target_link_libraries below is the only way a layer
# reaches another, so a dependency pointing the wrong way fails to link.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code everywhere: the static libraries of the layers also go into shared objects,
# the C interface's library and the Python module (bindings/). -fno-semantic-interposition lets the
# compiler inline and call directly within the project as it does without -fPIC: nothing of ours is
# meant to be replaced by another library's symbol at load time.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OFFROAD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OFFROAD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OFFROAD_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(OFFROAD_SANITIZE)
  # float-cast-overflow (a double out of an int's range, or NaN, converted to int) is UB but not
  # part of GCC's or Clang's -fsanitize=undefined group, so it is named on its own.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# Shipped data (soils, tyres) is found at run time relative to the source tree unless
# OFFROAD_DATA_DIR is set in the environment.
set(OFFROAD_DATA_DIR "${CMAKE_SOURCE_DIR}/scenarios")

add_subdirectory(tyre)
add_subdirectory(sim)
add_subdirectory(vehicle)
add_subdirectory(render)
add_subdirectory(scenarios)
add_subdirectory(bindings)

if(OFFROAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
