# sim/: the world. For now the tyre-to-world frame conversion; the ODE world, terrain and recorder
# arrive with issue 4.
add_library(offroad_sim STATIC contact_frame.cpp)
target_include_directories(offroad_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(offroad_sim PUBLIC offroad_tyre Eigen3::Eigen)
