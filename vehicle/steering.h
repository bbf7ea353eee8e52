// Steering: a rate-limited actuator turning the steering command into the mean steer angle, and
// Ackermann geometry giving each front wheel's angle, so that both wheel axes meet the rear axle
// line at one turn centre.
#pragma once

#include "vehicle/wheel.h"

namespace offroad::vehicle {

struct SteeringSpec {
  double max_angle_rad = 0.6981317007977318;  // 40 deg, limit of the mean angle (estimate); in (0, 80 deg)
  double max_rate_radps = 0.6108652381980153;  // 35 deg/s, hydrostatic steering (estimate); > 0
};

struct WheelSteer {
  double left_rad = 0.0;
  double right_rad = 0.0;
};

// The angle a wheel is steered to: the front wheels' Ackermann angles; the rear wheels do not steer.
constexpr double wheel_angle_rad(const WheelSteer& s, Wheel w) {
  return w == Wheel::front_left ? s.left_rad : (w == Wheel::front_right ? s.right_rad : 0.0);
}

// Ackermann angles for a mean (bicycle) angle delta (> 0 turns left): tan(delta_i) = L / (R -+ T/2)
// with R = L / tan(delta), the turn radius of the rear axle centre.
WheelSteer ackermann(double delta_rad, double wheelbase_m, double track_m);

class Steering {
 public:
  explicit Steering(const SteeringSpec& spec) : spec_(spec) {}
  // Moves the mean angle towards the command (clamped to the limit) by at most max_rate * dt.
  void update(double command_rad, double dt_s);
  double angle_rad() const { return angle_; }
  void set_angle(double rad) { angle_ = rad; }

 private:
  SteeringSpec spec_;
  double angle_ = 0.0;
};

}  // namespace offroad::vehicle
