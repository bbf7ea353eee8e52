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

// Path following with preview. Pure pursuit steers towards the point of the path one preview
// distance ahead of the rear axle. Stanley steers the front axle: heading error plus
// atan(k e / v) of its cross-track error e, with the path's heading taken one preview distance
// ahead of the front axle's closest point to lead the steering actuator's lag.
enum class PathLaw { pure_pursuit, stanley };

struct PathFollowerParams {
  double preview_m = 6.0;            // look-ahead distance; > 0
  double wheelbase_m = 2.3;          // of the bicycle the law assumes; > 0
  double max_steer_rad = 0.6;        // command limit; > 0
  PathLaw law = PathLaw::pure_pursuit;
  double stanley_gain = 1.5;         // k, 1/s (rad of steer per m of error at 1 m/s); > 0
};

class PathFollower {
 public:
  // `path` is a polyline of world (x, y) points, at least two, distinct.
  PathFollower(std::vector<Eigen::Vector2d> path, PathFollowerParams p);

  // The steer angle (> 0 left) for a rear-axle position, heading and forward speed.
  double steer(const Eigen::Vector2d& rear_axle_world, double heading_rad, double speed_mps = 1.0);

  // Moves the along-path progress to the point of the path nearest `point` (searched ahead of the
  // progress so far), without steering: for measuring a path that is not being followed.
  void track(const Eigen::Vector2d& point) { progress_m_ = project(point); }

  // Lateral distance of `point` from the path near the progress (> 0 left of it). The first and
  // last segments extend beyond the path's ends.
  double cross_track_error(const Eigen::Vector2d& point) const;
  double progress_m() const { return progress_m_; }
  double length_m() const { return cumulative_.back(); }
  const std::vector<Eigen::Vector2d>& path() const { return path_; }

 private:
  // Closest point on the path to `p` (its along-path position), searched from the last progress to
  // a window ahead of it, so that a path that crosses or retraces itself (laps of a circle) is
  // followed in order.
  double project(const Eigen::Vector2d& p) const;
  // The segment near the progress closest to `p`: its index and the fraction along it (which the
  // first and last segments let run outside [0, 1]).
  std::pair<std::size_t, double> nearest_segment(const Eigen::Vector2d& p) const;
  Eigen::Vector2d point_at(double s) const;
  double heading_at(double s) const;

  std::vector<Eigen::Vector2d> path_;
  std::vector<double> cumulative_;
  PathFollowerParams p_;
  double progress_m_ = 0.0;
};

}  // namespace offroad::scenarios
