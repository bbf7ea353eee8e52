#include "vehicle/steering.h"

#include <algorithm>
#include <cmath>

namespace offroad::vehicle {

WheelSteer ackermann(double delta, double wheelbase, double track) {
  // Written with tan(delta) rather than R so that delta = 0 needs no special case:
  // tan(delta_i) = L tan(delta) / (L -+ (T/2) tan(delta)).
  const double t = std::tan(delta);
  const double h = 0.5 * track * t;
  return {std::atan2(wheelbase * t, wheelbase - h), std::atan2(wheelbase * t, wheelbase + h)};
}

void Steering::update(double command, double dt) {
  const double target = std::clamp(command, -spec_.max_angle_rad, spec_.max_angle_rad);
  const double step = spec_.max_rate_radps * dt;
  angle_ += std::clamp(target - angle_, -step, step);
}

}  // namespace offroad::vehicle
