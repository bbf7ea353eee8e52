#include "render/camera.h"

#include <cmath>

namespace offroad::render {

bool parse_camera_mode(std::string_view text, CameraMode& mode) {
  if (text == "chase") mode = CameraMode::chase;
  else if (text == "side") mode = CameraMode::side;
  else if (text == "top") mode = CameraMode::top;
  else if (text == "fixed") mode = CameraMode::fixed;
  else return false;
  return true;
}

Camera CameraRig::update(const TractorView& tractor, double dt_s) {
  // Follow the middle of the wheelbase, a little above the axles.
  const Eigen::Vector3d middle = tractor.chassis_world * Eigen::Vector3d(0.5 * tractor.wheelbase_m, 0.0, 0.3);
  const Eigen::Vector3d forward = tractor.chassis_world.linear().col(0);
  Eigen::Vector2d heading(forward.x(), forward.y());
  if (heading.norm() < 1e-6) heading = heading_;  // pointing straight up or down: keep the last heading
  heading.normalize();
  // First-order smoothing, exact for any dt: the camera lags the tractor by the time constant.
  const double keep = (!started_ || settings_.follow_time_constant_s <= 0.0)
                          ? 0.0
                          : std::exp(-dt_s / settings_.follow_time_constant_s);
  target_ = keep * target_ + (1.0 - keep) * middle;
  heading_ = (keep * heading_ + (1.0 - keep) * heading).normalized();
  started_ = true;

  const Eigen::Vector3d h(heading_.x(), heading_.y(), 0.0);
  const Eigen::Vector3d left(-heading_.y(), heading_.x(), 0.0);
  Camera c;
  c.target_world = target_;
  switch (settings_.mode) {
    case CameraMode::chase: c.eye_world = target_ - 9.0 * h + 1.5 * left + Eigen::Vector3d(0, 0, 3.5); break;
    case CameraMode::side: c.eye_world = target_ - 10.0 * left + Eigen::Vector3d(0, 0, 1.5); break;
    case CameraMode::top:
      // Straight down, nudged back so that "up" on screen is the tractor's heading.
      c.eye_world = target_ - 0.01 * h + Eigen::Vector3d(0, 0, 25.0);
      break;
    case CameraMode::fixed: c.eye_world = settings_.fixed_eye_world; break;
  }
  return c;
}

}  // namespace offroad::render
