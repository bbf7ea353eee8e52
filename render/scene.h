// What the renderer draws: a read-only picture of one moment of a run, in world coordinates
// (right-handed, z up). The runner fills it from the world and the tractor; the renderer never sees
// simulation objects and never changes them.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "sim/soil_state.h"
#include "vehicle/wheel.h"

namespace offroad::render {

struct WheelView {
  Eigen::Vector3d centre_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d axle_left_world = Eigen::Vector3d::UnitY();  // unit, towards the wheel's left
  Eigen::Vector3d forward_world = Eigen::Vector3d::UnitX();    // unit, the wheel's heading
  double spin_angle_rad = 0.0;  // rotation about the axle, forward rolling positive
  double radius_m = 0.42;
  double width_m = 0.19;
  bool in_contact = true;
  Eigen::Vector3d contact_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();  // ground on tyre, N
  double sinkage_m = 0.0;
  double slip = 0.0;
  double slip_angle_rad = 0.0;
};

// A mounted implement, drawn as the box of uniform density with its mass and inertias.
struct ImplementView {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // the box's centre and axes, world
  Eigen::Vector3d size = Eigen::Vector3d(1.0, 1.0, 0.5);    // along its x, y, z, m
};

struct TractorView {
  // Chassis frame: origin at the middle of the rear axle, x forward, y left, z up.
  Eigen::Isometry3d chassis_world = Eigen::Isometry3d::Identity();
  double wheelbase_m = 2.3;
  double body_width_m = 0.7;
  double front_axle_roll_rad = 0.0;  // oscillation of the front axle beam about its pivot
  double front_pivot_height_m = 0.0; // pivot height above the rear axle centre (chassis z)
  vehicle::PerWheel<WheelView> wheels;
  bool has_drawbar = false;
  Eigen::Vector3d hitch_world = Eigen::Vector3d::Zero();
  double drawbar_pull_N = 0.0;
  std::array<ImplementView, 2> implements{};  // the first implement_count are drawn
  int implement_count = 0;
};

// A trailer on the tractor's hitch, drawn as a box on two wheels and a drawbar line to the eye.
struct TrailerView {
  bool present = false;
  // Trailer frame: origin at the middle of the axle (between the wheel centres), x forward, y left, z up.
  Eigen::Isometry3d body_world = Eigen::Isometry3d::Identity();
  double box_rear_m = -1.8, box_front_m = 1.8;  // the box along x
  double box_width_m = 1.9;
  double box_bottom_m = 0.2, box_top_m = 1.2;   // above the axle centre
  std::array<WheelView, 2> wheels;              // left, right
  Eigen::Vector3d eye_world = Eigen::Vector3d::Zero();
};

struct ConeView {
  Eigen::Vector3d base_world = Eigen::Vector3d::Zero();
  bool hit = false;
};

struct SceneView {
  double time_s = 0.0;
  TractorView tractor;
  TrailerView trailer;
  std::vector<ConeView> cones;
  std::vector<Eigen::Vector3d> course_world;  // a polyline drawn on the ground (e.g. the path)
  std::vector<std::string> hud_lines;         // top left, one a line
  bool force_arrows = false;
  // The soil's memory (sim/soil_state.h), drawn as ruts in the ground; nullptr: the terrain keeps
  // none, and the renderer paints rut bands behind the wheels instead.
  const sim::SoilState* soil_state = nullptr;
};

}  // namespace offroad::render
