// The tilt table (`terrain.shape: tilt_table`, ISO 16231-2 style): a flat hard platform, level for
// `tilt_hold`, then tilting at `tilt_rate` about a level axis up to `tilt_max`, the side towards
// `uphill_azimuth` rising. The run keeps the platform fixed as the world's ground and turns gravity
// instead (the run loop sets it before each step): for a rigid platform turning this slowly the two
// are the same up to the platform's own rotation, terms of order rate^2 and rate-dot
// (docs/models.md 13.3). Positions, velocities and roll measured in the world are therefore
// measured relative to the platform.
//
// TiltTableObserver watches the run and reports, as the tilt table metrics (kTiltTableMetrics):
//   lift-off   the platform angle at which the first wheel's load falls below kUnloadedShare of its
//              static load on the level platform (or it leaves the platform), and which wheel;
//   overturn   the tipping angle: the platform angle from which on the chassis's tilt from the
//              platform's normal grew faster than the platform tilts (no longer carried along
//              quasi-statically), in the spell that ends with both uphill wheels (the two nearest
//              the rising edge) unloaded and the chassis tilted kOverturnRollRad further than at
//              the first lift-off: the last angle of static equilibrium. A chassis that rolls onto
//              the front axle's stop and holds there ends its spell; one that bounces does too;
//   slide      the angle at which the chassis's points at the rear wheels' contacts move down the
//              platform faster than kSlideSpeedMps (the tread springs' quasi-static deflection
//              moves them a few mm/s at most; a tractor that tips rolls about the downhill one);
//   creep      the centre of mass's largest downhill displacement from where the tilting began,
//              up to the first lift-off or the slide: what static equilibrium keeps tiny.
// The run ends when an overturn (stop reason "overturn") or a slide ("slide") is detected.
#pragma once

#include <optional>

#include <Eigen/Dense>

#include "scenarios/run/run_loop.h"

namespace offroad::scenarios {

// The platform angle at time t: 0 for the hold, then rate (t - hold), up to the largest angle.
double platform_angle_rad(const TerrainSpec& terrain, double time_s);

// Gravity in the platform's (the world's) frame with the platform at `angle`: magnitude g, leaning
// down the platform away from the rising side u = (cos azimuth, sin azimuth, 0):
//   g_world = -g (sin(angle) u + cos(angle) z).
Eigen::Vector3d platform_gravity(const TerrainSpec& terrain, double angle_rad, double g_mps2);

class TiltTableObserver : public RunObserver {
 public:
  // A wheel counts as unloaded below this share of its static load on the level platform: 1 %,
  // about 95 N on a rear wheel of the default tractor. The uphill rear load falls by about 4 % of
  // its static value a degree near lift-off, so the threshold moves the angle by about 0.25 deg,
  // and it stays clear of the load's ripple while the wheel still carries (docs/scenarios.md).
  static constexpr double kUnloadedShare = 0.01;
  // The roll past the roll at the first lift-off that an overturn takes: twice the front axle's
  // usual oscillation stop (11 deg), so that the chassis's roll onto the stop does not count.
  static constexpr double kOverturnRollRad = 0.3839724354387525;  // 22 deg
  static constexpr double kSlideSpeedMps = 0.02;  // 20 mm/s

  explicit TiltTableObserver(const Simulation& simulation);
  void after_step(const StepState& st, RunSummary& summary, StopRequest& stop) override;
  void finish(const StepState& st, RunSummary& summary) override;

  std::optional<double> lift_off_angle_rad() const { return lift_off_; }
  std::optional<vehicle::Wheel> unloaded_wheel() const { return lift_off_wheel_; }
  std::optional<double> overturn_angle_rad() const { return overturn_; }
  std::optional<double> slide_angle_rad() const { return slide_; }
  double creep_m() const { return creep_m_; }

 private:
  const Simulation& sim_;
  Eigen::Vector3d downhill_;  // unit, in the platform
  vehicle::PerWheel<double> static_load_{};
  vehicle::PerWheel<bool> uphill_{};  // the two wheels nearest the rising edge
  std::optional<double> lift_off_, overturn_, slide_;
  std::optional<vehicle::Wheel> lift_off_wheel_;
  double lift_off_tilt_rad_ = 0.0;              // the chassis from the platform normal at the first lift-off
  double rate_radps_ = 0.0;                     // the platform's
  double last_tilt_rad_ = 0.0;                  // the chassis from the platform normal, the step before
  std::optional<double> runaway_since_rad_;     // platform angle: tilting away faster than the platform since
  double creep_m_ = 0.0;
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero();  // the centre of mass when the tilting starts
  bool started_ = false;
};

}  // namespace offroad::scenarios
