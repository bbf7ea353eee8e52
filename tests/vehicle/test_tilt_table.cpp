// Tilt table: the ground stays level and gravity turns slowly about the tractor's x axis, which for
// a rigid table is the same as raising it. On a hard surface with mu = 1 the uphill rear wheel
// unloads at the static overturning angle of an oscillating-axle tractor (facts.md section 3):
//   tan(beta) = (T_r/2)(a/L) / (h - (b/L) h_p),  a, b the CG distances to front and rear axle.
// With mu = 0.4 the tractor slides (at about atan 0.4 = 21.8 deg) long before it could tip.
#include <gtest/gtest.h>

#include "vehicle_test_support.h"

using namespace offroad;
using namespace offroad::test;

namespace {

struct TiltResult {
  double lift_off_deg = -1.0;  // uphill rear wheel load below 1 % of static
  double slide_deg = -1.0;     // centre of mass moved 0.1 m sideways
  bool rolled_over = false;
  Eigen::Vector3d start;
  std::size_t trouble = 0;
};

TiltResult tilt(double mu, double max_deg, double tyre_stiffness_factor = 1.0) {
  const vehicle::TractorSpec spec = spec_with_model("jurkat-brady");
  // The carcass's vertical stiffness of a strip model is its tyre file's rated_load / deflection.
  tyre::TyreSpec front = default_tractor().front_tyre, rear = default_tractor().rear_tyre;
  front.deflection_m /= tyre_stiffness_factor;
  rear.deflection_m /= tyre_stiffness_factor;
  Rig rig(sim::Terrain::flat({hard_soil(mu)}), spec, front, rear);
  vehicle::TractorControls parked;
  parked.drive.parking_brake = true;
  rig.run(2.0, parked);
  // 0.5 deg/s: slow enough that the roll dynamics (about 2 Hz) follow quasi-statically.
  constexpr double kRateDegPerS = 0.5;
  TiltResult r;
  const double dt = rig.world.step_s();
  for (double beta = 0.0; beta < max_deg; beta += kRateDegPerS * dt) {
    const double b = beta * kDeg;
    rig.world.set_gravity(Eigen::Vector3d(0.0, -9.81 * std::sin(b), -9.81 * std::cos(b)));  // downhill is -y
    if (!rig.tractor->step(parked)) break;
    const double load = rig.tractor->wheel(vehicle::Wheel::rear_left).forces().force_tyre_frame.z();
    if (r.lift_off_deg < 0.0 && load < 0.01 * rig.tractor->static_wheel_load_N(vehicle::Wheel::rear_left)) r.lift_off_deg = beta;
    // Sliding: the tractor moves downhill faster than the bristle deflections' slow growth
    // with the tilt (a few mm/s) could explain.
    if (r.slide_deg < 0.0 && rig.tractor->velocity().y() < -0.05) r.slide_deg = beta;
    if (r.lift_off_deg > 0.0 && r.slide_deg > 0.0) break;
  }
  r.rolled_over = rig.tractor->events().count(sim::EventKind::rollover) > 0;
  r.trouble = rig.tractor->events().count(sim::EventKind::numerical_trouble);
  return r;
}

// The closed form for a body of mass centre (x ahead of the rear axle, height z).
double overturning_deg(const vehicle::TractorSpec& s, double x, double z) {
  const double l = s.wheelbase_m;
  const double a = l - x;  // CG to front axle
  return std::atan((0.5 * s.rear.track_m * a / l) / (z - x / l * s.front_axle.pivot_height_m)) / kDeg;
}

double whole_tractor_deg(const vehicle::TractorSpec& s) { return overturning_deg(s, s.cg_ahead_of_rear_axle_m, s.cg_height_m); }

double chassis_deg(const vehicle::TractorSpec& s) {
  const double m_a = s.front_axle.mass_kg, m_c = s.mass_kg - m_a;
  // The axle's centre of mass at its wheel-centre height: R minus the static deflection on hard ground.
  const double w_front = 0.5 * s.mass_kg * 9.81 * s.cg_ahead_of_rear_axle_m / s.wheelbase_m;
  const tyre::TyreSpec& t = default_tractor().front_tyre;
  const double z_a = t.unloaded_radius_m - w_front * t.deflection_m / t.rated_load_N;
  return overturning_deg(s, (s.mass_kg * s.cg_ahead_of_rear_axle_m - m_a * s.wheelbase_m) / m_c,
                         (s.mass_kg * s.cg_height_m - m_a * z_a) / m_c);
}

}  // namespace

TEST(TiltTable, UphillRearWheelLiftsAtTheOscillatingAxleOverturningAngle) {
  const vehicle::TractorSpec& s = default_tractor().tractor;
  const double expected = chassis_deg(s);
  EXPECT_NEAR(whole_tractor_deg(s), 33.96, 0.01);  // the default tractor's figures, for the record
  EXPECT_NEAR(expected, 33.34, 0.01);
  const TiltResult r = tilt(1.0, 45.0);
  ASSERT_GT(r.lift_off_deg, 0.0);
  // 2 deg, the requirement. Tyre deflection takes about 1.8 deg of it (see the next test): the
  // downhill tyres compress, the uphill ones extend, and the chassis leans 2.4 deg towards the valley.
  EXPECT_NEAR(r.lift_off_deg, expected, 2.0);
  EXPECT_TRUE(r.slide_deg < 0.0 || r.slide_deg > r.lift_off_deg) << "slid at " << r.slide_deg << " deg";
  EXPECT_EQ(r.trouble, 0u);
  record("tilt table", "lift-off at %.2f deg; closed form %.2f deg (chassis CG), %.2f deg (whole tractor CG)", r.lift_off_deg,
         expected, whole_tractor_deg(s));
}

TEST(TiltTable, WithTenTimesStifferTyresTheDeflectionShareVanishes) {
  // How much tyre deflection accounts for: the same tilt with the tyres' vertical stiffness x 10.
  const TiltResult stiff = tilt(1.0, 45.0, 10.0);
  ASSERT_GT(stiff.lift_off_deg, 0.0);
  const double expected = chassis_deg(default_tractor().tractor);
  EXPECT_NEAR(stiff.lift_off_deg, expected, 0.5);  // deg: what is left is the ramp's lag and the stiff tyres' 0.2 deg
  record("tilt table, tyres x10 stiffer", "lift-off at %.2f deg", stiff.lift_off_deg);
}

TEST(TiltTable, WithLowFrictionItSlidesBeforeItTips) {
  const TiltResult r = tilt(0.4, 30.0);
  ASSERT_GT(r.slide_deg, 0.0);
  EXPECT_TRUE(r.lift_off_deg < 0.0) << "lifted at " << r.lift_off_deg << " deg";
  // Sliding starts where the slope's pull reaches the friction: tan(beta) = mu, within 2 deg
  // (the 0.1 m slide criterion and the bristle deflections come first).
  EXPECT_NEAR(r.slide_deg, std::atan(0.4) / kDeg, 2.0);
  EXPECT_EQ(r.trouble, 0u);
  record("tilt table, mu 0.4", "slides at %.2f deg", r.slide_deg);
}

TEST(TiltTable, TippingFurtherEndsInARolloverEventWithoutNaN) {
  Rig rig(sim::Terrain::flat({hard_soil(1.0)}), spec_with_model("jurkat-brady"));
  vehicle::TractorControls parked;
  parked.drive.parking_brake = true;
  rig.run(1.0, parked);
  bool stopped = false;
  for (double beta = 0.0; beta < 70.0 && !stopped; beta += 10.0 * rig.world.step_s()) {
    rig.world.set_gravity(Eigen::Vector3d(0.0, -9.81 * std::sin(beta * kDeg), -9.81 * std::cos(beta * kDeg)));
    stopped = !rig.tractor->step(parked);
  }
  rig.run(5.0, parked);
  const sim::EventLog& log = rig.tractor->events();
  ASSERT_NE(log.first(sim::EventKind::rollover), nullptr);
  EXPECT_EQ(log.count(sim::EventKind::numerical_trouble), 0u);
  const sim::RunEvent* lift = log.first(sim::EventKind::wheel_lift_off);
  ASSERT_NE(lift, nullptr);
  EXPECT_EQ(lift->wheel, vehicle::event_number(vehicle::Wheel::rear_left));  // the uphill rear wheel goes first
  EXPECT_TRUE(rig.tractor->stopped());
  EXPECT_TRUE(rig.tractor->position().allFinite());
}
