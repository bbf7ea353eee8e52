#include "sim/contact_frame.h"

#include <cmath>

namespace offroad::sim {

namespace {
// sin of the smallest angle between axle and normal for which a rolling direction is defined:
// below 1e-6 (0.06 mdeg) the cross product is noise.
constexpr double kMinSine = 1e-6;
}  // namespace

std::optional<ContactFrame> make_contact_frame(const Eigen::Vector3d& normal_world,
                                               const Eigen::Vector3d& axle_left_world) {
  const Eigen::Vector3d z = normal_world.normalized();
  const Eigen::Vector3d forward = axle_left_world.normalized().cross(z);
  const double sine = forward.norm();
  if (!(sine > kMinSine)) return std::nullopt;
  const Eigen::Vector3d x = forward / sine;
  return ContactFrame{x, z.cross(x), z};
}

Eigen::Vector3d tyre_to_world(const ContactFrame& f, const Eigen::Vector3d& v) {
  return v.x() * f.x_world + v.y() * f.y_world + v.z() * f.z_world;
}

Eigen::Vector3d world_to_tyre(const ContactFrame& f, const Eigen::Vector3d& v) {
  return {f.x_world.dot(v), f.y_world.dot(v), f.z_world.dot(v)};
}

double slip_angle_rad(const ContactFrame& f, const Eigen::Vector3d& v_contact_world) {
  const double vx = f.x_world.dot(v_contact_world);
  const double vy = f.y_world.dot(v_contact_world);
  return std::atan2(-vy, std::abs(vx));
}

}  // namespace offroad::sim
