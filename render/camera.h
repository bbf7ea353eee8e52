// Cameras that follow the tractor: chase (behind and above), side, top, or a fixed point, with
// smooth following so that the picture does not shake with the chassis.
#pragma once

#include <string_view>

#include <Eigen/Dense>

#include "render/scene.h"

namespace offroad::render {

struct Camera {
  Eigen::Vector3d eye_world{-8.0, -3.0, 4.0};
  Eigen::Vector3d target_world{0.0, 0.0, 0.5};
  double vertical_fov_deg = 45.0;
  // What is up on the screen and the sky's zenith: the opposite of gravity. World z but on a tilt
  // table, whose ground stays fixed while gravity turns (docs/models.md 13.3), so that the picture
  // shows the platform tilted under a level sky.
  Eigen::Vector3d up_world = Eigen::Vector3d::UnitZ();
};

enum class CameraMode { chase, side, top, fixed };

// "chase", "side", "top", "fixed"; false for anything else.
bool parse_camera_mode(std::string_view text, CameraMode& mode);

struct CameraSettings {
  CameraMode mode = CameraMode::chase;
  Eigen::Vector3d fixed_eye_world{-10.0, -10.0, 6.0};  // for `fixed`: where the camera stands
  double follow_time_constant_s = 0.4;  // smoothing of the followed position and heading; >= 0
};

class CameraRig {
 public:
  explicit CameraRig(CameraSettings settings) : settings_(settings) {}
  // The camera for this moment; `dt_s` is the time since the last call (0 on the first).
  Camera update(const TractorView& tractor, double dt_s);

 private:
  CameraSettings settings_;
  bool started_ = false;
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d heading_{1.0, 0.0};
};

}  // namespace offroad::render
