#include "scenarios/run/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenarios/spec/run_metrics.h"

namespace offroad::scenarios {

double load_transfer_ratio(const vehicle::PerWheel<double>& fz) {
  double left = 0.0, right = 0.0;
  for (vehicle::Wheel w : vehicle::all_wheels) (vehicle::is_left(w) ? left : right) += fz[w];
  return left + right > 0.0 ? (right - left) / (right + left) : 0.0;
}

MetricsObserver::MetricsObserver(const Scenario& scenario) : s_(scenario) {
  lift_off_.fill(std::numeric_limits<double>::quiet_NaN());
}

void MetricsObserver::after_step(const StepState& st, RunSummary&, StopRequest&) {
  const double step = last_position_ ? (st.position - *last_position_).norm() : 0.0;
  distance_ += step;
  last_position_ = st.position;
  memory_ = st.memory;
  for (vehicle::Wheel w : vehicle::all_wheels) {
    if (!std::isfinite(st.rut_left_m[w])) continue;
    max_rut_ = std::max(max_rut_, st.rut_left_m[w]);
    rut_sum_[w] += st.rut_left_m[w] * step;
    rut_distance_[w] += step;
  }
  for (vehicle::Wheel w : vehicle::all_wheels) min_wheel_load_ = std::min(min_wheel_load_, st.wheel_load_N[w]);
  const double ltr = load_transfer_ratio(st.wheel_load_N);
  max_ltr_ = std::max(max_ltr_, std::abs(ltr));
  // The first wheel lift-off: a wheel on the ground at the last step is off it now. The lateral
  // acceleration there is the turn's centripetal one, speed over ground times yaw rate (> 0 to the
  // left), the figure field studies of overturns quote.
  if (last_contact_ && std::isnan(lift_off_[0])) {
    for (vehicle::Wheel w : vehicle::all_wheels)
      if ((*last_contact_)[w] && !st.in_contact[w] && std::isnan(lift_off_[0]))  // the first in wheel order
        lift_off_ = {st.time_s, st.roll_rad, st.speed_over_ground_mps * st.yaw_rate_radps, st.speed_over_ground_mps, ltr,
                     static_cast<double>(vehicle::event_number(w))};
  }
  last_contact_ = st.in_contact;
  // Slide-off: the rear axle's velocity over the step against the heading.
  if (last_rear_axle_ && std::isnan(slide_off_time_) && st.dt_s > 0.0) {
    const Eigen::Vector2d v = (st.rear_axle_xy - *last_rear_axle_) / st.dt_s;
    const Eigen::Vector2d heading(std::cos(st.heading_rad), std::sin(st.heading_rad));
    const double along = v.dot(heading), across = heading.x() * v.y() - heading.y() * v.x();
    if (v.norm() > kSlideOffSpeedMps && std::atan2(std::abs(across), std::abs(along)) > kSlideOffAngleRad) {
      slide_off_time_ = st.time_s;
      slide_off_speed_ = st.speed_over_ground_mps;
    }
  }
  last_rear_axle_ = st.rear_axle_xy;
  peak_yaw_rate_ = std::max(peak_yaw_rate_, std::abs(st.yaw_rate_radps));
  max_roll_ = std::max(max_roll_, std::abs(st.roll_rad));
  max_pitch_ = std::max(max_pitch_, std::abs(st.pitch_rad));
  if (st.has_course) {
    max_path_deviation_ = std::max(max_path_deviation_, std::abs(st.path_deviation_m));
    sum_sq_deviation_ += st.path_deviation_m * st.path_deviation_m;
    ++deviation_samples_;
  }
  if (st.time_s > 0.5 * s_.duration_s) {
    if (st.speed_over_ground_mps >= kRatioSpeedMps) {
      half_sum_crab_ += std::atan2(st.lateral_mps, std::abs(st.forward_mps));
      ++half_crab_samples_;
    }
    half_sum_steer_ += st.steer_rad;
    half_sum_speed_ += st.forward_mps;
    half_sum_yaw_rate_ += st.yaw_rate_radps;
    half_sum_rear_slip_ += st.rear_slip;
    ++half_samples_;
  }
}

void MetricsObserver::on_row(const StepState& st) {
  ++rows_;
  peak_lateral_acceleration_ = std::max(peak_lateral_acceleration_, std::abs(st.lateral_acceleration_mps2));
}

void MetricsObserver::finish(const StepState& st, RunSummary& summary) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector2d start_xy(s_.initial.x_m, s_.initial.y_m);
  const Eigen::Vector2d start_heading(std::cos(s_.initial.heading_rad), std::sin(s_.initial.heading_rad));
  const Eigen::Vector2d moved = st.rear_axle_xy - start_xy;
  const Eigen::Vector2d left_of_start(-start_heading.y(), start_heading.x());
  const double half = half_samples_ > 0 ? 1.0 / half_samples_ : nan;
  // The crab angle's mean stands for the second half only when it is defined at half its steps at least.
  const bool crab_defined = half_samples_ > 0 && 2 * half_crab_samples_ >= half_samples_;
  const long cones_hit = std::count_if(summary.events.begin(), summary.events.end(),
                                       [](const SummaryEvent& e) { return e.kind == "cone hit"; });
  const bool stalled = !std::isnan(summary.metric(std::string(kStallMetrics[0])));
  const auto mean_rut = [&](vehicle::Wheel w) { return rut_distance_[w] > 0.0 ? rut_sum_[w] / rut_distance_[w] : nan; };
  // In the order of kRunMetrics.
  const std::array<double, kRunMetrics.size()> values = {
      summary.end_time_s,
      distance_,
      st.rear_axle_xy.x(),
      st.rear_axle_xy.y(),
      st.heading_rad,
      moved.dot(left_of_start),
      rows_ > 0 ? peak_lateral_acceleration_ : nan,
      peak_yaw_rate_,
      max_roll_,
      max_pitch_,
      std::isfinite(min_wheel_load_) ? min_wheel_load_ : nan,
      max_ltr_,
      static_cast<double>(cones_hit),
      deviation_samples_ > 0 ? max_path_deviation_ : nan,
      deviation_samples_ > 0 ? std::sqrt(sum_sq_deviation_ / deviation_samples_) : nan,
      crab_defined ? half_sum_crab_ / half_crab_samples_ : nan,
      half_sum_steer_ * half,
      half_sum_speed_ * half,
      half_sum_yaw_rate_ * half,
      half_sum_rear_slip_ * half,
      stalled ? 1.0 : 0.0,
      memory_ ? max_rut_ : nan,
      mean_rut(vehicle::Wheel::front_left),
      mean_rut(vehicle::Wheel::front_right),
      mean_rut(vehicle::Wheel::rear_left),
      mean_rut(vehicle::Wheel::rear_right),
      lift_off_[0],
      lift_off_[1],
      lift_off_[2],
      lift_off_[3],
      lift_off_[4],
      lift_off_[5],
      slide_off_time_,
      // The first of lift-off and slide-off.
      std::isnan(slide_off_time_) || (!std::isnan(lift_off_[0]) && lift_off_[0] <= slide_off_time_) ? lift_off_[3]
                                                                                                      : slide_off_speed_,
  };
  std::vector<std::pair<std::string, double>> front;
  for (std::size_t i = 0; i < values.size(); ++i) front.emplace_back(std::string(kRunMetrics[i]), values[i]);
  summary.metrics.insert(summary.metrics.begin(), front.begin(), front.end());

  if (half_samples_ == 0) {
    for (std::string_view m : {run_metric("second_half_crab_angle_rad"), run_metric("second_half_steer_rad"),
                               run_metric("second_half_speed_mps"), run_metric("second_half_yaw_rate_radps"),
                               run_metric("second_half_rear_slip")})
      summary.undefined.emplace_back(std::string(m), "the run ended before half its duration");
  } else if (!crab_defined) {
    char why[160];
    std::snprintf(why, sizeof why, "the speed over ground was below %.2g m/s at %d of the second half's %d steps",
                  kRatioSpeedMps, half_samples_ - half_crab_samples_, half_samples_);
    summary.undefined.emplace_back(std::string(run_metric("second_half_crab_angle_rad")), why);
  }
  if (!std::isfinite(min_wheel_load_)) summary.undefined.emplace_back(std::string(run_metric("min_wheel_load_N")), "no step was taken");
  if (rows_ == 0)
    summary.undefined.emplace_back(std::string(run_metric("peak_lateral_acceleration_mps2")),
                                   "the run has no time-series row (it is measured over the row interval)");
  if (deviation_samples_ == 0)
    for (std::string_view m : {run_metric("max_path_deviation_m"), run_metric("rms_path_deviation_m")})
      summary.undefined.emplace_back(std::string(m), "the scenario has no course centreline to deviate from");
  constexpr const char* kNoMemory = "the terrain keeps no memory (terrain.memory: off, or no soft soil)";
  for (vehicle::Wheel w : vehicle::all_wheels) {
    if (rut_distance_[w] > 0.0) continue;
    const std::string metric = std::string(vehicle::name(w)) + "_rut_depth_m";
    summary.undefined.emplace_back(metric, memory_ ? "the wheel left no rut on soft soil (it did not roll on one)" : kNoMemory);
  }
  if (!memory_) summary.undefined.emplace_back(std::string(run_metric("max_rut_depth_m")), kNoMemory);
  if (std::isnan(lift_off_[0]))
    for (std::string_view m : {run_metric("lift_off_time_s"), run_metric("lift_off_roll_rad"),
                               run_metric("lift_off_lateral_acceleration_mps2"), run_metric("lift_off_speed_mps"),
                               run_metric("lift_off_load_transfer_ratio"), run_metric("lift_off_wheel")})
      summary.undefined.emplace_back(std::string(m), "no wheel lifted off the ground");
  if (std::isnan(slide_off_time_))
    summary.undefined.emplace_back(std::string(run_metric("slide_off_time_s")), "the tractor did not slide");
  if (std::isnan(lift_off_[0]) && std::isnan(slide_off_time_))
    summary.undefined.emplace_back(std::string(run_metric("critical_speed_mps")), "no wheel lifted off and the tractor did not slide");
  // Whatever else is not a number (a state that went non-finite: numerical trouble) says so too.
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isfinite(values[i])) continue;
    const bool explained = std::any_of(summary.undefined.begin(), summary.undefined.end(),
                                       [&](const auto& u) { return u.first == kRunMetrics[i]; });
    if (!explained) summary.undefined.emplace_back(std::string(kRunMetrics[i]), "not finite: the run ended in " + summary.stop_reason);
  }
}

}  // namespace offroad::scenarios
