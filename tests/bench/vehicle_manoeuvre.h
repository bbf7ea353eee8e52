// The vehicle benchmarks' run, shared so that their real-time factors compare: 20 s at 1 kHz in
// gear 5 at full throttle, straight for 10 s, then a steady turn.
#pragma once

#include "vehicle/tractor.h"

namespace offroad::bench {

inline constexpr double kRunSeconds = 20.0;

inline vehicle::TractorControls controls_at(double t) {
  vehicle::TractorControls c;
  c.drive.gear = 5;
  c.drive.throttle = 1.0;
  c.steer_rad = t < 10.0 ? 0.0 : 0.25;  // straight, then a steady turn
  return c;
}

}  // namespace offroad::bench
