// Closed-loop drivers: a speed controller (PI on the governed engine speed or throttle) and a path
// follower with preview (pure pursuit) over a path of waypoints. Plain functions of the state they
// are given, with the little memory a controller needs (the integral, the path progress).
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace offroad::scenarios {

// PI control of forward speed through a command in [0, 1] (throttle or governed-speed fraction).
struct SpeedControllerParams {
  double target_mps = 5.0;        // > 0
  double proportional_per_mps = 0.4;   // command per m/s of error; >= 0
  double integral_per_m = 0.15;        // command per metre of accumulated error; >= 0
  double feedforward = 0.0;            // command at zero error; in [0, 1]
};

class SpeedController {
 public:
  explicit SpeedController(SpeedControllerParams p) : p_(p) {}
  // The command for this step; the integral does not wind up while the command is saturated.
  double update(double target_mps, double speed_mps, double dt_s);

 private:
  SpeedControllerParams p_;
  double integral_ = 0.0;
};

// Pure pursuit: steer towards the point of the path one preview distance ahead.
struct PathFollowerParams {
  double preview_m = 6.0;            // look-ahead distance; > 0
  double wheelbase_m = 2.3;          // of the bicycle the law assumes; > 0
  double max_steer_rad = 0.6;        // command limit; > 0
};

class PathFollower {
 public:
  // `path` is a polyline of world (x, y) points, at least two, distinct.
  PathFollower(std::vector<Eigen::Vector2d> path, PathFollowerParams p);

  // The steer angle (> 0 left) for a rear-axle position and heading.
  double steer(const Eigen::Vector2d& rear_axle_world, double heading_rad);

  // Lateral distance of `point` from the path (> 0 left of it), and the along-path position.
  double cross_track_error(const Eigen::Vector2d& point) const;
  double progress_m() const { return progress_m_; }
  double length_m() const { return cumulative_.back(); }
  const std::vector<Eigen::Vector2d>& path() const { return path_; }

 private:
  // Closest point on the path to `p`, searched forward from the last progress (so that a path
  // that crosses itself is followed in order).
  double project(const Eigen::Vector2d& p) const;
  Eigen::Vector2d point_at(double s) const;

  std::vector<Eigen::Vector2d> path_;
  std::vector<double> cumulative_;
  PathFollowerParams p_;
  double progress_m_ = 0.0;
};

}  // namespace offroad::scenarios
