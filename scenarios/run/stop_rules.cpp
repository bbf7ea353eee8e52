#include "scenarios/run/stop_rules.h"

#include <cmath>
#include <string>

#include "scenarios/spec/course.h"
#include "scenarios/spec/run_metrics.h"

namespace offroad::scenarios {

using vehicle::Wheel;

ConeObserver::ConeObserver(const Simulation& simulation)
    : sim_(simulation), hit_(simulation.scenario().course.cones.size(), false) {}

void ConeObserver::after_step(const StepState& st, RunSummary& summary, StopRequest&) {
  const std::vector<Cone>& cones = sim_.scenario().course.cones;
  const CompiledScenario& c = sim_.compiled();
  for (std::size_t k = 0; k < cones.size(); ++k) {
    if (hit_[k]) continue;
    for (Wheel w : vehicle::all_wheels) {
      const Eigen::Vector3d p = sim_.tractor().wheel(w).geometry().point_world;
      const double half_width = 0.5 * (is_front(w) ? c.front_tyre.section_width_m : c.rear_tyre.section_width_m);
      if ((Eigen::Vector2d(p.x(), p.y()) - cones[k].position).norm() < half_width + kConeBaseRadiusM) {
        hit_[k] = true;
        ++hits_;
        summary.events.push_back({"cone hit", st.time_s, w, static_cast<double>(k), "cone index"});
        break;
      }
    }
  }
}

StopRules::StopRules(const Simulation& simulation, const ConeObserver& cones)
    : rules_(simulation.scenario().stop), tractor_(simulation.tractor()), cones_(cones), stall_(rules_.stall_hold_s) {}

void StopRules::after_step(const StepState& st, RunSummary& summary, StopRequest& stop) {
  const vehicle::Tractor& t = tractor_;
  const double now = st.time_s;
  const bool left_unloaded = !t.wheel(Wheel::front_left).in_contact() && !t.wheel(Wheel::rear_left).in_contact();
  const bool right_unloaded = !t.wheel(Wheel::front_right).in_contact() && !t.wheel(Wheel::rear_right).in_contact();
  if (!stop.stop && !rolled_over_ && (std::abs(st.roll_rad) > rules_.rollover_roll_rad || left_unloaded || right_unloaded)) {
    summary.events.push_back({"rollover", now, std::nullopt, st.roll_rad, "roll angle, rad"});
    rolled_over_ = true;
    // Asked to, the run goes on to the hull's ground contact (the tractor stops itself there).
    if (!rules_.rollover_to_ground_contact) {
      summary.stop_reason = "rollover";
      stop.stop = true;
    }
  }
  if (rules_.stall && !stalled_) {
    const bool was_holding = stall_.holding();
    const bool detected =
        stall_.update(std::abs(st.forward_mps) < rules_.stall_speed_mps && st.rear_slip > rules_.stall_slip, now);
    if (stall_.holding() && !was_holding) {
      began_steer_rad_ = st.steer_rad;
      began_fl_alpha_rad_ = t.wheel(Wheel::front_left).forces().slip_angle_rad;
      began_fr_alpha_rad_ = t.wheel(Wheel::front_right).forces().slip_angle_rad;
      began_rear_slip_ = st.rear_slip;
    }
    if (detected) {
      stalled_ = true;
      summary.events.push_back({"stall", stall_.began_s(), std::nullopt, began_steer_rad_, "steer angle when it began, rad"});
      // In the order of kStallMetrics.
      const double values[kStallMetrics.size()] = {stall_.began_s(), now, began_steer_rad_, began_fl_alpha_rad_,
                                                   began_fr_alpha_rad_, began_rear_slip_};
      for (std::size_t i = 0; i < kStallMetrics.size(); ++i)
        summary.metrics.emplace_back(std::string(kStallMetrics[i]), values[i]);
      if (rules_.stop_on_stall && !stop.stop) {  // a rollover in the same step is what ended the run
        summary.stop_reason = "stall";
        stop.stop = true;
      }
    }
  }
  if (!stop.stop && st.has_course && rules_.off_course && std::abs(st.path_deviation_m) > rules_.off_course_m) {
    summary.events.push_back({"off course", now, std::nullopt, st.path_deviation_m, "path deviation, m"});
    summary.stop_reason = "off course";
    stop.stop = true;
  }
  if (!stop.stop && rules_.stop_on_cone_hit && cones_.hits() > 0) {
    summary.stop_reason = "cone hit";
    stop.stop = true;
  }
}

}  // namespace offroad::scenarios
