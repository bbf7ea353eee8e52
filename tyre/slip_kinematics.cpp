#include "tyre/slip_kinematics.h"

#include <cassert>
#include <cmath>

namespace offroad::tyre {

namespace {
// Below this distance from s = -1 the wheel is treated as locked: 1/(1 + s) would exceed 1e9 and
// the whole patch slides at full soil strength anyway (j/K > 1e7 for any tread point).
constexpr double kLockedMargin = 1e-9;
}  // namespace

KinematicGradient kinematic_gradient(double slip, double slip_angle_rad) {
  assert(slip >= -1.0 && slip <= 1.0);
  const double t = std::tan(slip_angle_rad);
  if (slip >= 0.0) return {slip, (1.0 - slip) * t, false};  // eq. 4.6 / 4.7
  const double rolling = 1.0 + slip;
  if (rolling <= kLockedMargin) return {-1.0, t, true};
  return {slip / rolling, t / rolling, false};  // eq. 4.4 / 4.5 with signed skid
}

double slip_at_radius(double slip, double r_from, double r_to) {
  if (slip >= 1.0) return 1.0;    // spinning on the spot: U = 0 for any radius
  if (slip <= -1.0) return -1.0;  // locked: omega = 0 for any radius
  const double q_from = slip >= 0.0 ? 1.0 / (1.0 - slip) : 1.0 + slip;  // eq. 4.8 / 4.9 inverted
  const double q_to = q_from * r_to / r_from;
  return q_to >= 1.0 ? 1.0 - 1.0 / q_to : q_to - 1.0;
}

}  // namespace offroad::tyre
