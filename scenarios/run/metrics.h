// The run's metrics (scenarios/spec/run_metrics.h names them): peaks, extremes and second-half
// means accumulated after every step, the lateral acceleration's peak at the rows, and the final
// pose, put at the front of the summary's metrics when the run ends. Definitions: docs/scenarios.md.
#pragma once

#include <array>
#include <limits>
#include <optional>

#include "scenarios/run/run_loop.h"

namespace offroad::scenarios {

// The speed over ground below which a ratio of speeds (the crab angle) is undefined at a step.
inline constexpr double kRatioSpeedMps = 0.05;

// The load transfer ratio of the wheels' vertical loads, (F_right - F_left) / (F_right + F_left):
// > 0 with the right side loaded more (a left turn on level ground), +-1 with one side off the
// ground; 0 when no wheel carries a load.
double load_transfer_ratio(const vehicle::PerWheel<double>& wheel_load_N);

// Slide-off (metrics slide_off_time_s, critical_speed_mps): the rear axle's velocity more than
// this from the heading while it moves faster than kSlideOffSpeedMps. The rear axle of a gripping
// tractor moves along its heading but for the rear tyres' slip angles; the tyre models here give
// their peak side force at 10-20 deg (the soft soils the latest), so beyond 30 deg the rear tyres
// are well past it and the tractor slides (estimate). A tractor crabbing on a slope in a turn
// reaches 15 deg while it still holds its line.
inline constexpr double kSlideOffAngleRad = 0.5235987755982988;  // 30 deg
inline constexpr double kSlideOffSpeedMps = 0.3;

// Reads only the measured step states (and the scenario's start and duration), so that a scripted
// sequence of states gives each metric's known answer (tests/scenarios/run/test_metrics.cpp).
class MetricsObserver : public RunObserver {
 public:
  explicit MetricsObserver(const Scenario& scenario);
  void after_step(const StepState& st, RunSummary& summary, StopRequest& stop) override;
  void on_row(const StepState& st) override;
  void finish(const StepState& st, RunSummary& summary) override;

 private:
  const Scenario& s_;
  std::optional<Eigen::Vector3d> last_position_;  // the start is the first state seen
  double peak_lateral_acceleration_ = 0.0, peak_yaw_rate_ = 0.0, max_roll_ = 0.0, max_pitch_ = 0.0;
  double min_wheel_load_ = std::numeric_limits<double>::infinity();
  double max_ltr_ = 0.0, max_path_deviation_ = 0.0, sum_sq_deviation_ = 0.0;
  int deviation_samples_ = 0, rows_ = 0;
  double distance_ = 0.0;
  // Means over the second half of the run (a steady state, for the sideslope and circle studies);
  // the crab angle's over the steps where it is defined.
  double half_sum_crab_ = 0.0, half_sum_steer_ = 0.0, half_sum_speed_ = 0.0, half_sum_yaw_rate_ = 0.0,
         half_sum_rear_slip_ = 0.0;
  int half_samples_ = 0, half_crab_samples_ = 0;
  // Ruts (terrain memory): the deepest any wheel left, and each wheel's distance-weighted sum.
  bool memory_ = false;
  double max_rut_ = 0.0;
  vehicle::PerWheel<double> rut_sum_{}, rut_distance_{};
  // Stability: the state at the first wheel lift-off (time, roll, centripetal acceleration, speed,
  // load transfer ratio) and the first slide-off's time and speed; NaN until they happen.
  std::optional<vehicle::PerWheel<bool>> last_contact_;
  std::optional<Eigen::Vector2d> last_rear_axle_;
  std::array<double, 6> lift_off_;  // time, roll, centripetal acceleration, speed, LTR, wheel
  double slide_off_time_ = std::numeric_limits<double>::quiet_NaN();
  double slide_off_speed_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace offroad::scenarios
