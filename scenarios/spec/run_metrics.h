// The names of the metrics a run reports, in the order it reports them (summary.yaml, the study
// results' columns): the one list that the run's metrics observer fills and a study file's
// `metrics` may name. The stall metrics come last, and only when the run stalled.
#pragma once

#include <array>
#include <string_view>

namespace offroad::scenarios {

inline constexpr std::array<std::string_view, 34> kRunMetrics = {
    "end_time_s",
    "distance_m",
    "final_x_m",
    "final_y_m",
    "final_heading_rad",
    "lateral_drift_m",
    "peak_lateral_acceleration_mps2",
    "peak_yaw_rate_radps",
    "max_roll_rad",
    "max_pitch_rad",
    "min_wheel_load_N",
    "max_load_transfer_ratio",
    "cones_hit",
    "max_path_deviation_m",
    "rms_path_deviation_m",
    "second_half_crab_angle_rad",
    "second_half_steer_rad",
    "second_half_speed_mps",
    "second_half_yaw_rate_radps",
    "second_half_rear_slip",
    "stalled",
    "max_rut_depth_m",
    "fl_rut_depth_m",
    "fr_rut_depth_m",
    "rl_rut_depth_m",
    "rr_rut_depth_m",
    "lift_off_time_s",
    "lift_off_roll_rad",
    "lift_off_lateral_acceleration_mps2",
    "lift_off_speed_mps",
    "lift_off_load_transfer_ratio",
    "lift_off_wheel",
    "slide_off_time_s",
    "critical_speed_mps",
};

inline constexpr std::array<std::string_view, 6> kStallMetrics = {
    "stall_time_s",
    "stall_detected_time_s",
    "stall_steer_rad",
    "stall_front_left_slip_angle_rad",
    "stall_front_right_slip_angle_rad",
    "stall_rear_slip",
};

// A run metric's name, checked against kRunMetrics when compiled: run_metric("distance_m").
consteval std::string_view run_metric(std::string_view name) {
  for (std::string_view m : kRunMetrics)
    if (m == name) return m;
  throw "not a name of kRunMetrics";  // a compile error in a constant evaluation
}

}  // namespace offroad::scenarios
