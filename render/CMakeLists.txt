# render/: OSMesa frames and video. Empty until issue 6; the target fixes its place in the layering
# (render reads sim and vehicle state, never writes it).
add_library(offroad_render INTERFACE)
target_link_libraries(offroad_render INTERFACE offroad_vehicle PkgConfig::OSMESA)
