find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per layer; each test file mirrors a source file (tests/tyre/test_soil.cpp
# tests tyre/soil.cpp, ...). Tests may depend on any layer: fixtures come from the shipped
# parameter files through the scenarios loader (tests/support/shipped.h), so every test program
# that uses them links offroad_scenarios, whatever layer it tests.
file(GLOB TYRE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tyre/test_*.cpp)
add_executable(test_tyre ${TYRE_TESTS})
target_link_libraries(test_tyre PRIVATE offroad_tyre offroad_scenarios GTest::gtest_main)
gtest_discover_tests(test_tyre DISCOVERY_TIMEOUT 60)

file(GLOB SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/test_*.cpp)
# The soil state's allocation test replaces the global operator new, so it is a program of its own
# and the rest of test_sim runs with the ordinary one.
list(FILTER SIM_TESTS EXCLUDE REGEX "/test_soil_state_allocation\\.cpp$")
add_executable(test_sim ${SIM_TESTS})
target_link_libraries(test_sim PRIVATE offroad_sim offroad_scenarios GTest::gtest_main)
gtest_discover_tests(test_sim DISCOVERY_TIMEOUT 60)

add_executable(test_soil_state_allocation ${CMAKE_CURRENT_SOURCE_DIR}/sim/test_soil_state_allocation.cpp)
target_link_libraries(test_soil_state_allocation PRIVATE offroad_sim GTest::gtest_main)
gtest_discover_tests(test_soil_state_allocation DISCOVERY_TIMEOUT 60)

file(GLOB VEHICLE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vehicle/test_*.cpp)
add_executable(test_vehicle ${VEHICLE_TESTS})
target_link_libraries(test_vehicle PRIVATE offroad_vehicle offroad_scenarios GTest::gtest_main)
gtest_discover_tests(test_vehicle DISCOVERY_TIMEOUT 60)

file(GLOB_RECURSE SCENARIO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/test_*.cpp)
# The terrain memory's allocation test replaces the global operator new: a program of its own.
list(FILTER SCENARIO_TESTS EXCLUDE REGEX "/test_terrain_memory_allocation\\.cpp$")
add_executable(test_scenarios ${SCENARIO_TESTS})
target_link_libraries(test_scenarios PRIVATE offroad_scenarios GTest::gtest_main)
target_compile_definitions(test_scenarios PRIVATE
  OFFROAD_BINARY="$<TARGET_FILE:offroad>"
  OFFROAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_scenarios offroad)
gtest_discover_tests(test_scenarios DISCOVERY_TIMEOUT 60)

add_executable(test_terrain_memory_allocation ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/run/test_terrain_memory_allocation.cpp)
target_link_libraries(test_terrain_memory_allocation PRIVATE offroad_scenarios GTest::gtest_main)
target_compile_definitions(test_terrain_memory_allocation PRIVATE OFFROAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_terrain_memory_allocation DISCOVERY_TIMEOUT 60)

file(GLOB RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/test_*.cpp)
add_executable(test_render ${RENDER_TESTS})
target_link_libraries(test_render PRIVATE offroad_render offroad_scenarios GTest::gtest_main)
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60)

add_test(NAME cluster_doc_scripts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/doc_scripts.sh)  # docs/cluster.md shows scripts/slurm/ in full

# The Python module's pytest tests (tests/python), one ctest each file, run by the interpreter the
# module is built for (bindings/python) with PYTHONPATH=build/python.
if(TARGET offroad_python)
  file(GLOB PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${PYTHON_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
             COMMAND ${OFFROAD_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python_${test_name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;OFFROAD_BINARY=$<TARGET_FILE:offroad>;OFFROAD_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

if(OFFROAD_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The C interface from a program compiled as C (bindings/c/offroad_tyre.h), against `offroad tyre`.
add_executable(test_c_api ${CMAKE_CURRENT_SOURCE_DIR}/c/test_c_api.c)
target_link_libraries(test_c_api PRIVATE offroad_c m)
set_target_properties(test_c_api PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
add_test(NAME CApi.FyAlphaAgainstTheCommandLine COMMAND test_c_api $<TARGET_FILE:offroad> ${PROJECT_SOURCE_DIR})
