// The course's cones and the scenario's stop rules, as run observers.
#pragma once

#include <vector>

#include "scenarios/run/run_events.h"
#include "scenarios/run/run_loop.h"

namespace offroad::scenarios {

// A cone is hit when a tyre's contact passes within half the tyre's width plus the cone's base
// radius of it: a "cone hit" event (value: the cone's index), once per cone.
class ConeObserver : public RunObserver {
 public:
  explicit ConeObserver(const Simulation& simulation);
  void after_step(const StepState& st, RunSummary& summary, StopRequest& stop) override;
  const std::vector<bool>& hit() const { return hit_; }
  int hits() const { return hits_; }

 private:
  const Simulation& sim_;
  std::vector<bool> hit_;
  int hits_ = 0;
};

// The stop conditions of the scenario's `stop` section, checked after every step in this order:
// rollover (roll angle, or both wheels of one side unloaded; with stop.rollover_to_ground_contact
// the event only, the run going on to the hull's ground contact), stall (forward speed below the
// threshold while the rear wheels' mean slip is above theirs, held; records the stall metrics
// with the state when the condition began, and the time it was detected), off course, and a cone hit.
class StopRules : public RunObserver {
 public:
  StopRules(const Simulation& simulation, const ConeObserver& cones);
  void after_step(const StepState& st, RunSummary& summary, StopRequest& stop) override;

 private:
  const StopSpec& rules_;
  const vehicle::Tractor& tractor_;
  const ConeObserver& cones_;
  HeldCondition stall_;
  bool stalled_ = false;
  bool rolled_over_ = false;  // the rollover event is recorded once
  // When the stall condition began: the steer, the front wheels' slip angles, the rear slip.
  double began_steer_rad_ = 0.0, began_fl_alpha_rad_ = 0.0, began_fr_alpha_rad_ = 0.0, began_rear_slip_ = 0.0;
};

}  // namespace offroad::scenarios
