# vehicle/: the tractor in ODE. Empty until issue 4; the target exists so that the layering
# (vehicle -> sim -> tyre) is fixed in the build from the start.
add_library(offroad_vehicle INTERFACE)
target_link_libraries(offroad_vehicle INTERFACE offroad_sim PkgConfig::ODE)
