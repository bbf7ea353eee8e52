// Driveline, steering and drawbar against their closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/shipped.h"
#include "vehicle/drawbar.h"
#include "vehicle/driveline.h"
#include "vehicle/steering.h"

using namespace offroad::vehicle;

namespace {
// The components as the shipped default tractor has them; the expected values are written in
// their fields, so they hold for any values the file gives.
const TractorSpec& shipped() { return offroad::test::shipped_tractor("default-2wd").tractor; }
}  // namespace

TEST(Engine, GovernorGivesFullTorqueAtRatedAndNoneAtHighIdle) {
  const EngineSpec& e = shipped().driveline.engine;
  const double friction_rated = e.friction_torque_Nm;
  EXPECT_NEAR(engine_torque(e, 1.0, e.rated_speed_radps), e.rated_torque_Nm - friction_rated, 1e-9);
  const double high_idle = e.rated_speed_radps * (1.0 + e.governor_droop);
  EXPECT_NEAR(engine_torque(e, 1.0, high_idle), -friction_rated * (1.0 + e.governor_droop), 1e-9);
  EXPECT_NEAR(engine_torque(e, 1.0, e.peak_torque_speed_radps),
              e.rated_torque_Nm * (1.0 + e.torque_backup) - friction_rated * e.peak_torque_speed_radps / e.rated_speed_radps,
              1e-9);
  // Zero throttle: governed at idle, below the clutch-slip speed: no drive at all.
  EXPECT_NEAR(engine_torque(e, 0.0, 0.0), 0.0, 1e-12);
  double slope = 0.0;
  engine_torque(e, 1.0, 0.5 * (e.rated_speed_radps + high_idle), &slope);
  const double h = 1e-6;
  const double w = 0.5 * (e.rated_speed_radps + high_idle);
  EXPECT_NEAR(slope, (engine_torque(e, 1.0, w + h) - engine_torque(e, 1.0, w - h)) / (2 * h), 1e-4);
}

TEST(Driveline, OpenDifferentialSplitsTorqueEquallyAndALockedOneTiesTheWheels) {
  const DrivelineSpec& spec = shipped().driveline;
  Driveline d(spec);
  PerWheel<WheelCoupling> w{};
  for (auto& c : w) c.inertia_kg_m2 = 10.0;
  w[Wheel::rear_left].tyre_torque_Nm = -100.0;  // one rear wheel held back harder
  PerWheel<double> out{};
  DrivelineControls c;  // neutral: no engine
  d.step(c, w, 1e-3, out);
  const double& rl = out[Wheel::rear_left];
  const double& rr = out[Wheel::rear_right];
  // Open differential in neutral: nothing holds the carrier, so the loaded wheel turns on its
  // own inertia and the other does not move.
  EXPECT_NEAR(rl, 1e-3 * -100.0 / 10.0, 1e-12);
  EXPECT_NEAR(rr, 0.0, 1e-15);
  // In gear the engine holds the carrier back: the torque now reaches both wheels equally,
  // the half-difference still taking the loaded wheel back on its own.
  c.gear = 1;
  d.step(c, w, 1e-3, out);
  EXPECT_LT(rl, 0.0);
  EXPECT_NEAR(rl - rr, 1e-3 * -100.0 / 10.0, 1e-9);  // half-difference: (I/2 + I/2) per unit
  c.gear = 0;
  c.diff_lock = true;
  d.step(c, w, 1e-3, out);
  EXPECT_EQ(rl, rr);
  EXPECT_NEAR(rl, 1e-3 * -100.0 / 20.0, 1e-12);  // both wheels' inertia against the torque
}

TEST(Driveline, ParkingBrakeHoldsUpToItsCapacityAndSlipsBeyond) {
  const DrivelineSpec& spec = shipped().driveline;
  Driveline d(spec);
  PerWheel<WheelCoupling> w{};
  for (auto& c : w) c.inertia_kg_m2 = 40.0;
  DrivelineControls c;
  c.parking_brake = true;
  PerWheel<double> out{};
  w[Wheel::rear_left].tyre_torque_Nm = w[Wheel::rear_right].tyre_torque_Nm = 0.9 * spec.brakes.parking_brake_torque_Nm;
  d.step(c, w, 1e-3, out);
  EXPECT_LT(std::abs(out[Wheel::rear_left]), spec.brakes.lock_speed_radps);  // held
  w[Wheel::rear_left].tyre_torque_Nm = w[Wheel::rear_right].tyre_torque_Nm = 1.5 * spec.brakes.parking_brake_torque_Nm;
  d.step(c, w, 1e-3, out);
  // slips at capacity
  EXPECT_NEAR(out[Wheel::rear_left], 1e-3 * 0.5 * spec.brakes.parking_brake_torque_Nm / 40.0, 1e-9);
}

TEST(Steering, AckermannAxesMeetAtTheTurnCentre) {
  const double l = 2.3, t = 1.5, delta = 0.3;
  const WheelSteer s = ackermann(delta, l, t);
  const double r = l / std::tan(delta);  // turn radius of the rear axle centre
  EXPECT_NEAR(std::tan(s.left_rad), l / (r - 0.5 * t), 1e-12);
  EXPECT_NEAR(std::tan(s.right_rad), l / (r + 0.5 * t), 1e-12);
  const WheelSteer z = ackermann(0.0, l, t);
  EXPECT_EQ(z.left_rad, 0.0);
  EXPECT_EQ(z.right_rad, 0.0);
}

TEST(Steering, ActuatorIsRateLimited) {
  const SteeringSpec& spec = shipped().steering;
  Steering s(spec);
  s.update(1.0, 0.1);
  EXPECT_NEAR(s.angle_rad(), spec.max_rate_radps * 0.1, 1e-12);
  for (int i = 0; i < 100; ++i) s.update(1.0, 0.1);
  EXPECT_NEAR(s.angle_rad(), spec.max_angle_rad, 1e-12);
}

TEST(Drawbar, AsabeDraftAndRegularisedStandstill) {
  DrawbarSpec d;
  d.kind = DrawbarKind::asabe_d497;
  // A chisel plough in ASABE's units: A = 91 N/(m cm), B = 5.4 N/(m cm km/h), C = 0, width 3 m,
  // depth 15 cm, fine soil F_i = 1: draft = 91 + 5.4 * 7.2 km/h per m and cm.
  d.a_N_per_m2 = 100.0 * 91.0;
  d.b_N_s_per_m3 = 360.0 * 5.4;
  d.width_m = 3.0;
  d.depth_m = 0.15;
  const double expected = (91.0 + 5.4 * 7.2) * 3.0 * 15.0;
  EXPECT_NEAR(draft_N(d, 2.0), expected, 1e-9 * expected);
  EXPECT_NEAR(drawbar_force_N(d, 2.0), -expected, 1e-9 * expected);
  EXPECT_NEAR(drawbar_force_N(d, 0.0), 0.0, 1e-12);
  EXPECT_GT(drawbar_force_N(d, -0.001), 0.0);  // holds against backing into it
}
