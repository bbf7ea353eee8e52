#include "scenarios/run/drivers.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace offroad::scenarios {

double SpeedController::update(double target_mps, double speed_mps, double dt_s) {
  const double error = target_mps - speed_mps;
  const double unclamped = p_.feedforward + p_.proportional_per_mps * error + p_.integral_per_m * (integral_ + error * dt_s);
  const double command = std::clamp(unclamped, 0.0, 1.0);
  // Anti-windup: integrate only while the command is not held at a limit by the error's sign.
  if (unclamped == command || (unclamped > 1.0 && error < 0.0) || (unclamped < 0.0 && error > 0.0)) integral_ += error * dt_s;
  return command;
}

PathFollower::PathFollower(std::vector<Eigen::Vector2d> path, PathFollowerParams p) : path_(std::move(path)), p_(p) {
  assert(path_.size() >= 2);
  cumulative_.push_back(0.0);
  for (std::size_t i = 1; i < path_.size(); ++i) cumulative_.push_back(cumulative_.back() + (path_[i] - path_[i - 1]).norm());
}

Eigen::Vector2d PathFollower::point_at(double s) const {
  if (s <= 0.0) return path_.front();
  if (s >= cumulative_.back()) {
    // Beyond the end the path continues straight along its last segment.
    const Eigen::Vector2d dir = (path_.back() - path_[path_.size() - 2]).normalized();
    return path_.back() + dir * (s - cumulative_.back());
  }
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - cumulative_.begin()) - 1;
  const double f = (s - cumulative_[i]) / (cumulative_[i + 1] - cumulative_[i]);
  return path_[i] + f * (path_[i + 1] - path_[i]);
}

std::pair<std::size_t, double> PathFollower::nearest_segment(const Eigen::Vector2d& p) const {
  // The window ahead: far enough for any step's travel and the preview, short of the next lap.
  const double window = std::max(20.0, 3.0 * p_.preview_m);
  std::size_t best_i = 0;
  double best_f = 0.0, best_d = 1e300;
  const std::size_t last = path_.size() - 2;
  for (std::size_t i = 0; i + 1 < path_.size(); ++i) {
    if (cumulative_[i + 1] < progress_m_ - 1e-9) continue;  // behind the progress already made
    if (cumulative_[i] > progress_m_ + window) break;
    const Eigen::Vector2d a = path_[i], b = path_[i + 1];
    double f = (p - a).dot(b - a) / (b - a).squaredNorm();
    f = std::min(f, i == last ? 1e300 : 1.0);
    f = std::max(f, i == 0 ? -1e300 : 0.0);
    const double d = (a + f * (b - a) - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best_i = i;
      best_f = f;
    }
  }
  return {best_i, best_f};
}

double PathFollower::project(const Eigen::Vector2d& p) const {
  const auto [i, f] = nearest_segment(p);
  const double s = cumulative_[i] + f * (cumulative_[i + 1] - cumulative_[i]);
  return std::max(s, progress_m_);
}

double PathFollower::heading_at(double s) const {
  const Eigen::Vector2d d = point_at(s + 0.5) - point_at(s - 0.5);
  return std::atan2(d.y(), d.x());
}

double PathFollower::steer(const Eigen::Vector2d& rear_axle, double heading, double speed) {
  if (p_.law == PathLaw::stanley) {
    const Eigen::Vector2d front = rear_axle + p_.wheelbase_m * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    progress_m_ = project(front);
    const double e = cross_track_error(front);  // > 0 left of the path: steer right
    double heading_error = heading_at(progress_m_ + p_.preview_m) - heading;
    heading_error = std::atan2(std::sin(heading_error), std::cos(heading_error));
    // The speed floor keeps the gain finite when starting from rest.
    const double steer = heading_error + std::atan(-p_.stanley_gain * e / std::max(speed, 0.5));
    return std::clamp(steer, -p_.max_steer_rad, p_.max_steer_rad);
  }
  progress_m_ = project(rear_axle);
  const Eigen::Vector2d goal = point_at(progress_m_ + p_.preview_m);
  const Eigen::Vector2d d = goal - rear_axle;
  // Angle of the goal from the heading, and the pure-pursuit arc through it:
  // curvature = 2 sin(eta) / L_d, steer = atan(wheelbase * curvature).
  const double eta = std::atan2(d.y(), d.x()) - heading;
  const double lookahead = std::max(d.norm(), 1e-6);
  const double curvature = 2.0 * std::sin(eta) / lookahead;
  return std::clamp(std::atan(p_.wheelbase_m * curvature), -p_.max_steer_rad, p_.max_steer_rad);
}

double PathFollower::cross_track_error(const Eigen::Vector2d& p) const {
  const auto [i, f] = nearest_segment(p);
  const Eigen::Vector2d a = path_[i], t = path_[i + 1] - a;
  const Eigen::Vector2d q = a + f * t;
  const double d = (p - q).norm();
  return (t.x() * (p - q).y() - t.y() * (p - q).x()) >= 0.0 ? d : -d;
}

}  // namespace offroad::scenarios
