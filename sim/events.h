// Named run events: what happened, to which wheel, when, with the value that showed it. A run
// records them into a log of fixed capacity so that recording never allocates once the run is
// under way (the capacity is reserved when the log is made).
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace offroad::sim {

enum class EventKind {
  rollover,            // the chassis tipped past the rollover angle; value = tilt from the ground normal, rad
  frame_ground_contact,  // a hull point (chassis or safety frame) reached the ground; value = its depth below
                         // the ground, m; what = the part ("ROPS top left", ...)
  wheel_lift_off,      // a wheel lost ground contact; value = clearance of the wheel's lowest point, m
  wheel_touch_down,    // a wheel regained ground contact; value = penetration, m
  numerical_trouble,   // a non-finite value or a failed solve; value = the offending number (NaN kept)
  solver_warning,      // a tyre model reported a not-converged or unbracketed solve; value = status code
};

constexpr std::string_view to_string(EventKind kind) {
  switch (kind) {
    case EventKind::rollover: return "rollover";
    case EventKind::frame_ground_contact: return "frame ground contact";
    case EventKind::wheel_lift_off: return "wheel lift-off";
    case EventKind::wheel_touch_down: return "wheel touch-down";
    case EventKind::numerical_trouble: return "numerical trouble";
    case EventKind::solver_warning: return "solver warning";
  }
  return "unknown";
}

struct RunEvent {
  EventKind kind = EventKind::numerical_trouble;
  int wheel = -1;          // the wheel's number (vehicle/wheel.h: event_number, event_wheel); -1: none
  double time_s = 0.0;
  double value = 0.0;
  std::string_view what;   // a static string naming the quantity ("Fx", "chassis position", ...)
};

// Events of one run. Beyond the capacity further events are counted but not stored, so that a run
// that goes wrong every step cannot grow memory.
class EventLog {
 public:
  explicit EventLog(std::size_t capacity = 1024) { events_.reserve(capacity); }

  void record(const RunEvent& e) {
    ++total_;
    if (events_.size() < events_.capacity()) events_.push_back(e);
  }
  void clear() {
    events_.clear();
    total_ = 0;
  }

  const std::vector<RunEvent>& events() const { return events_; }
  std::size_t total() const { return total_; }  // including those not stored
  std::size_t count(EventKind kind) const {
    std::size_t n = 0;
    for (const RunEvent& e : events_) n += e.kind == kind;
    return n;
  }
  const RunEvent* first(EventKind kind) const {
    for (const RunEvent& e : events_)
      if (e.kind == kind) return &e;
    return nullptr;
  }

 private:
  std::vector<RunEvent> events_;
  std::size_t total_ = 0;
};

}  // namespace offroad::sim
