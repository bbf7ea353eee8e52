# vehicle/: the tractor in ODE: description, bodies and joint, driveline, steering, drawbar, and the
# per-wheel coupling to the tyre models (vehicle -> sim -> tyre).
add_library(offroad_vehicle STATIC
  driveline.cpp
  steering.cpp
  drawbar.cpp
  ballast.cpp
  implement.cpp
  wheel_ground.cpp
  soil_memory.cpp
  tractor.cpp
  tractor_spec_fields.cpp
  trailer.cpp
)
target_include_directories(offroad_vehicle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(offroad_vehicle PUBLIC offroad_sim offroad_tyre PkgConfig::ODE)
