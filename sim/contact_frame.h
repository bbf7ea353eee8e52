// The one conversion between the tyre axis system of tyre/tyre_model.h (x forward along the wheel
// plane, y left in the ground plane, z up along the ground normal) and the world frame (right-
// handed, z up). Every force a tyre model returns reaches the world through this file.
#pragma once

#include <Eigen/Dense>
#include <optional>

namespace offroad::sim {

struct ContactFrame {
  Eigen::Vector3d x_world;  // forward: the wheel plane's intersection with the ground plane
  Eigen::Vector3d y_world;  // left, in the ground plane
  Eigen::Vector3d z_world;  // the ground normal, out of the ground
};

// The frame at a contact with ground normal `normal_world` for a wheel whose spin axis points along
// `axle_left_world` (towards the wheel's left). Empty when the axle is (nearly) along the normal,
// i.e. the wheel lies flat and has no rolling direction.
std::optional<ContactFrame> make_contact_frame(const Eigen::Vector3d& normal_world,
                                               const Eigen::Vector3d& axle_left_world);

Eigen::Vector3d tyre_to_world(const ContactFrame& frame, const Eigen::Vector3d& v_tyre);
Eigen::Vector3d world_to_tyre(const ContactFrame& frame, const Eigen::Vector3d& v_world);

// Slip angle of the tyre convention: alpha > 0 when the contact point moves to the right of the
// wheel plane. Measured against |v_x| so that it keeps its meaning when reversing.
// Requires a non-zero ground-plane velocity.
double slip_angle_rad(const ContactFrame& frame, const Eigen::Vector3d& v_contact_world);

}  // namespace offroad::sim
