// Rollover, a wheel in the air, reversing: the run goes on or stops with a named event, never NaN.
// Numerical trouble is reported with wheel, time and value.
#include <gtest/gtest.h>

#include <limits>

#include "vehicle/wheel_ground.h"
#include "vehicle_test_support.h"

using namespace offroad;
using namespace offroad::test;

TEST(RunEvents, ReversingOnSoilGoesBackwardsWithoutTrouble) {
  Rig rig(sim::Terrain::flat({table41_soil()}), spec_with_model("jurkat-brady"));
  vehicle::TractorControls c;
  c.drive.gear = -1;
  c.drive.throttle = 0.8;
  c.steer_rad = 0.2;
  rig.run(8.0, c);
  const vehicle::Tractor& t = *rig.tractor;
  EXPECT_FALSE(t.stopped());
  EXPECT_LT(t.forward_speed_mps(), -0.3);  // m/s, backwards
  EXPECT_EQ(t.events().count(sim::EventKind::numerical_trouble), 0u);
  for (vehicle::Wheel w : vehicle::all_wheels) {
    const vehicle::WheelForces& f = t.wheel(w).forces();
    EXPECT_TRUE(f.force_tyre_frame.allFinite());
    EXPECT_GE(f.slip, -1.0);
    EXPECT_LE(f.slip, 1.0);
  }
  // Driving backwards the rear tyres push backwards: Fx < 0 at the driven wheels.
  EXPECT_LT(t.wheel(vehicle::Wheel::rear_left).forces().force_tyre_frame.x(), 0.0);
}

TEST(RunEvents, AWheelInTheAirCarriesNothingAndTheRunGoesOn) {
  // A block 0.35 m high under the left wheels' path: the left front wheel climbs it, the front
  // axle reaches its stop, and wheels leave the ground and land again.
  sim::Heightfield f;
  f.columns = 41;
  f.rows = 11;
  f.spacing_m = 0.5;
  f.origin_m = {-5.0, -2.5};
  f.heights_m.assign(static_cast<std::size_t>(f.columns * f.rows), 0.0);
  // A bump 0.35 m high, 1 m long, under the left front wheel's path at x = 6..7 m.
  for (int row = 0; row < f.rows; ++row)
    for (int col = 0; col < f.columns; ++col) {
      const double x = f.origin_m.x() + col * f.spacing_m;
      const double y = f.origin_m.y() + (f.rows - 1 - row) * f.spacing_m;
      if (x >= 6.0 && x <= 7.0 && y > 0.4) f.heights_m[static_cast<std::size_t>(row * f.columns + col)] = 0.35;
    }
  Rig rig(sim::Terrain::heightfield({hard_soil(0.8)}, f), spec_with_model("jurkat-brady"), vehicle::Placement{0, 0, 0, 1.0});
  vehicle::TractorControls c;
  c.drive.gear = 3;
  c.drive.throttle = 0.6;
  rig.run(12.0, c);
  const sim::EventLog& log = rig.tractor->events();
  const sim::RunEvent* lift = log.first(sim::EventKind::wheel_lift_off);
  ASSERT_NE(lift, nullptr);
  EXPECT_GE(lift->wheel, 0);
  EXPECT_GT(lift->time_s, 0.0);
  EXPECT_GT(log.count(sim::EventKind::wheel_touch_down), 0u);
  EXPECT_EQ(log.count(sim::EventKind::numerical_trouble), 0u);
  EXPECT_FALSE(rig.tractor->stopped());
  EXPECT_TRUE(rig.tractor->position().allFinite());
}

namespace {
// A model that fails: NaN forces.
class BrokenModel final : public tyre::TyreModel {
 public:
  std::string_view name() const override { return "broken"; }
  tyre::TyreForces evaluate(const tyre::OperatingPoint& op, tyre::WarmStart*) const override {
    tyre::TyreForces f;
    f.fz_N = op.load_N;
    f.fx_N = std::numeric_limits<double>::quiet_NaN();
    f.fy_N = 0.0;
    return f;
  }
};
}  // namespace

TEST(RunEvents, NumericalTroubleIsReportedWithWheelTimeAndValue) {
  BrokenModel broken;
  tyre::Soil soil = hard_soil(0.8);
  vehicle::WheelSoil ws;
  ws.model = &broken;
  ws.soil = &soil;
  ws.vertical = vehicle::VerticalLoadTable(broken, soil, 0.204, 0.36, 130e3, 30e3);
  ws.slip_stiffness_N = 4e4;
  ws.cornering_stiffness_N_per_rad = 1.5e4;
  vehicle::WheelGroundParams p;
  p.wheel = vehicle::Wheel::rear_right;
  vehicle::WheelGround w(p, {ws});
  sim::GroundPoint ground;
  const vehicle::ContactGeometry g = vehicle::contact_geometry({0, 0, 0.38}, {0, 1, 0}, 0.42, ground);
  ASSERT_TRUE(g.in_contact);
  sim::EventLog log;
  const vehicle::WheelForces& f = w.evaluate(g, {1.0, 0, 0}, 2.0, 1.25, 1e-3, log);
  const sim::RunEvent* e = log.first(sim::EventKind::numerical_trouble);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->wheel, vehicle::event_number(vehicle::Wheel::rear_right));
  EXPECT_EQ(e->time_s, 1.25);
  EXPECT_TRUE(std::isnan(e->value));
  EXPECT_EQ(e->what, "Fx");
  EXPECT_TRUE(f.force_tyre_frame.allFinite());  // policy: the last good forces are held
}
