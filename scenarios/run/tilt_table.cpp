#include "scenarios/run/tilt_table.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "scenarios/spec/run_metrics.h"

namespace offroad::scenarios {

using vehicle::Wheel;

double platform_angle_rad(const TerrainSpec& t, double time_s) {
  if (time_s <= t.tilt_hold_s) return 0.0;
  return std::min(t.tilt_rate_radps * (time_s - t.tilt_hold_s), t.tilt_max_rad);
}

Eigen::Vector3d platform_gravity(const TerrainSpec& t, double angle_rad, double g_mps2) {
  const Eigen::Vector3d u(std::cos(t.uphill_azimuth_rad), std::sin(t.uphill_azimuth_rad), 0.0);
  return -g_mps2 * (std::sin(angle_rad) * u + std::cos(angle_rad) * Eigen::Vector3d::UnitZ());
}

TiltTableObserver::TiltTableObserver(const Simulation& simulation) : sim_(simulation) {
  const TerrainSpec& t = simulation.scenario().terrain;
  const Eigen::Vector3d u(std::cos(t.uphill_azimuth_rad), std::sin(t.uphill_azimuth_rad), 0.0);
  downhill_ = -u;
  rate_radps_ = t.tilt_rate_radps;
  const vehicle::Tractor& tractor = simulation.tractor();
  // The uphill wheels: the two whose centres lie furthest towards the rising edge (the left pair
  // for a tractor with its left side uphill, the front pair for one facing uphill).
  std::array<std::pair<double, Wheel>, 4> along{};
  for (std::size_t i = 0; i < vehicle::all_wheels.size(); ++i) {
    const Wheel w = vehicle::all_wheels[i];
    // From the spec: a wheel's geometry is first measured in the first step.
    const vehicle::TractorSpec& spec = tractor.spec();
    const double track = is_front(w) ? spec.front.track_m : spec.rear.track_m;
    const Eigen::Vector3d local(is_front(w) ? spec.wheelbase_m : 0.0, (is_left(w) ? 0.5 : -0.5) * track, 0.0);
    along[i] = {(tractor.rotation() * local).dot(u), w};
    static_load_[w] = tractor.static_wheel_load_N(w);
  }
  std::stable_sort(along.begin(), along.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  uphill_[along[0].second] = uphill_[along[1].second] = true;
}

void TiltTableObserver::after_step(const StepState& st, RunSummary& summary, StopRequest& stop) {
  const vehicle::Tractor& tractor = *st.tractor;
  const double angle = st.platform_angle_rad;
  if (!started_ && angle > 0.0) {
    started_ = true;
    start_ = tractor.cg_position();
    last_tilt_rad_ = tractor.tilt_from_normal_rad();
  }
  if (!started_) return;

  auto unloaded = [&](Wheel w) {
    return !tractor.wheel(w).in_contact() || st.wheel_load_N[w] < kUnloadedShare * static_load_[w];
  };
  if (!lift_off_) {
    for (Wheel w : vehicle::all_wheels)
      if (unloaded(w)) {
        lift_off_ = angle;
        lift_off_wheel_ = w;
        lift_off_tilt_rad_ = tractor.tilt_from_normal_rad();
        summary.events.push_back({"wheel unloaded", st.time_s, w, angle, "platform angle, rad"});
        break;
      }
  }
  if (!lift_off_ && !slide_) creep_m_ = std::max(creep_m_, (tractor.cg_position() - start_).dot(downhill_));

  // Overturn: the chassis's tilt from the platform's normal growing faster than the platform
  // tilts (it is no longer carried along quasi-statically) since some angle, until it has rolled
  // away with both uphill wheels unloaded.
  const double tilt = tractor.tilt_from_normal_rad();
  const double tilt_rate = (tilt - last_tilt_rad_) / st.dt_s;
  last_tilt_rad_ = tilt;
  if (tilt_rate <= rate_radps_) {
    runaway_since_rad_.reset();
  } else if (!runaway_since_rad_) {
    runaway_since_rad_ = angle;
  }
  bool uphill_off = true;
  for (Wheel w : vehicle::all_wheels)
    if (uphill_[w] && !unloaded(w)) uphill_off = false;
  if (!overturn_ && lift_off_ && uphill_off && runaway_since_rad_ && tilt > lift_off_tilt_rad_ + kOverturnRollRad) {
    overturn_ = *runaway_since_rad_;
    summary.events.push_back({"overturn", st.time_s, std::nullopt, *overturn_, "platform angle, rad"});
    if (!stop.stop) {
      summary.stop_reason = "overturn";
      stop.stop = true;
    }
  }

  // Slide: the chassis's material points at the rear wheels' contacts (the chassis carries them,
  // the brakes hold them) moving down the platform; a tractor that tips rolls about the downhill
  // one and leaves it in place, where its centre of mass would move. While the chassis tilts away
  // (a tipping in progress) the points off the tipping axis move with it: not a slide.
  double contact_mps = 0.0;
  int downhill_contacts = 0;
  for (Wheel w : {Wheel::rear_left, Wheel::rear_right}) {
    if (!tractor.wheel(w).in_contact()) continue;
    const Eigen::Vector3d r = tractor.wheel(w).geometry().point_world - tractor.position();
    contact_mps += (tractor.velocity() + tractor.angular_velocity().cross(r)).dot(downhill_);
    ++downhill_contacts;
  }
  if (downhill_contacts > 0) contact_mps /= downhill_contacts;
  if (!slide_ && !overturn_ && !runaway_since_rad_ && contact_mps > kSlideSpeedMps) {
    slide_ = angle;
    summary.events.push_back({"slide", st.time_s, std::nullopt, angle, "platform angle, rad"});
    if (!stop.stop) {
      summary.stop_reason = "slide";
      stop.stop = true;
    }
  }
}

void TiltTableObserver::finish(const StepState& st, RunSummary& summary) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const double values[kTiltTableMetrics.size()] = {
      lift_off_.value_or(nan),
      lift_off_wheel_ ? static_cast<double>(vehicle::event_number(*lift_off_wheel_)) : nan,
      overturn_.value_or(nan),
      slide_.value_or(nan),
      started_ ? creep_m_ : nan,
      st.platform_angle_rad,
  };
  for (std::size_t i = 0; i < kTiltTableMetrics.size(); ++i)
    summary.metrics.emplace_back(std::string(kTiltTableMetrics[i]), values[i]);
  // Why a metric has no value: the other outcome came first, or the run ended before it could.
  const std::string ended = summary.stop_reason == "end of time"
                                ? "the platform did not tilt far enough (terrain.tilt_max, or the run's duration)"
                                : "the run ended in " + summary.stop_reason + " first";
  if (!lift_off_) {
    summary.undefined.emplace_back(std::string(kTiltTableMetrics[0]), slide_ ? "the tractor slid before a wheel unloaded" : ended);
    summary.undefined.emplace_back(std::string(kTiltTableMetrics[1]), "no wheel unloaded");
  }
  if (!overturn_)
    summary.undefined.emplace_back(std::string(kTiltTableMetrics[2]), slide_ ? "the tractor slid before it overturned" : ended);
  if (!slide_)
    summary.undefined.emplace_back(std::string(kTiltTableMetrics[3]), overturn_ ? "the tractor overturned before it slid" : ended);
  if (!started_) summary.undefined.emplace_back(std::string(kTiltTableMetrics[4]), "the run ended before the tilting began");
}

}  // namespace offroad::scenarios
