#include "scenarios/run/run_events.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace offroad::scenarios {

bool HeldCondition::update(bool holds, double now_s) {
  if (!holds) {
    began_s_ = -1.0;
    counted_ = false;
    return false;
  }
  if (began_s_ < 0.0) began_s_ = now_s;
  if (counted_ || now_s - began_s_ < hold_s_ - 1e-9) return false;  // 1e-9: a hold of whole steps
  counted_ = true;
  return true;
}

StateEvents::StateEvents(double steer_stop_rad, StateEventThresholds thresholds)
    : steer_stop_rad_(steer_stop_rad), th_(thresholds), stuck_(th_.stuck_hold_s), sliding_(th_.slide_hold_s) {}

bool StateEvents::stuck_now(const StepState& st) const {
  return std::abs(st.forward_mps) < th_.stuck_speed_mps && st.rear_slip > th_.stuck_slip &&
         st.rear_rim_speed_mps > th_.stuck_rim_speed_mps;
}

bool StateEvents::sliding_now(const StepState& st) const {
  return st.downhill_mps > th_.slide_downhill_mps && std::abs(st.lateral_mps) > std::abs(st.forward_mps);
}

void StateEvents::after_step(const StepState& st, RunSummary& summary, StopRequest&) {
  if (stuck_.update(stuck_now(st), st.time_s))
    summary.events.push_back({"stuck", stuck_.began_s(), std::nullopt, st.rear_slip, "rear wheels' mean slip"});
  if (sliding_.update(sliding_now(st), st.time_s))
    summary.events.push_back({"sliding downhill", sliding_.began_s(), std::nullopt, st.downhill_mps, "speed down the fall line, m/s"});
  const double off_stop = steer_stop_rad_ - std::abs(st.steer_rad);
  if (!at_stop_ && off_stop <= th_.steer_stop_margin_rad) {
    at_stop_ = true;
    summary.events.push_back({"steering at stop", st.time_s, std::nullopt, st.steer_rad, "steer angle, rad"});
  } else if (at_stop_ && off_stop > std::numbers::pi / 180.0) {
    at_stop_ = false;
  }
}

void StateEvents::finish(const StepState& st, RunSummary& summary) {
  char line[200];
  // A run the stall rule stopped ended stuck on purpose: that is the state it looked for.
  // Only a state that has held long enough to count (its event was recorded) is how the run ended.
  if (stuck_.counted() && summary.stop_reason != "stall") {
    std::snprintf(line, sizeof line,
                  "the run ended stuck: forward speed %.3g m/s with the rear wheels' mean slip %.3g, since %.3f s",
                  st.forward_mps, st.rear_slip, stuck_.began_s());
    summary.warnings.emplace_back(line);
  }
  if (sliding_.counted()) {
    std::snprintf(line, sizeof line, "the run ended sliding downhill at %.3g m/s (forward speed %.3g m/s), since %.3f s",
                  st.downhill_mps, st.forward_mps, sliding_.began_s());
    summary.warnings.emplace_back(line);
  }
  if (summary.stop_reason == "rollover" || summary.stop_reason == "ground contact" ||
      summary.stop_reason == "numerical trouble") {
    std::snprintf(line, sizeof line, "the run ended in %s at %.3f s", summary.stop_reason.c_str(), summary.end_time_s);
    summary.warnings.emplace_back(line);
  }
}

}  // namespace offroad::scenarios
