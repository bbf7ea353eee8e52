// The course's cones and the scenario's stop rules, as run observers.
#pragma once

#include <vector>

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
// rollover (roll angle, or both wheels of one side unloaded), stall (forward speed below the
// threshold while the rear wheels' mean slip is above theirs, held; records the stall metrics),
// off course, and a cone hit.
class StopRules : public RunObserver {
 public:
  StopRules(const Simulation& simulation, const ConeObserver& cones);
  void after_step(const StepState& st, RunSummary& summary, StopRequest& stop) override;

 private:
  const StopSpec& rules_;
  const vehicle::Tractor& tractor_;
  const ConeObserver& cones_;
  double stall_since_ = -1.0;
  bool stalled_ = false;
};

}  // namespace offroad::scenarios
