// Spinning on the spot: a tractor stalled against a drawbar load it cannot pull, throttle open,
// reaches s -> 1 at the rear wheels without NaN or blow-up.
#include <gtest/gtest.h>

#include <string>

#include "vehicle_test_support.h"

using namespace offroad;
using namespace offroad::test;

TEST(Spin, StalledTractorWithTheThrottleOpenSpinsItsRearWheels) {
  vehicle::TractorSpec spec = default_tractor().tractor;  // default model (tabulated) on both axles
  Rig rig(sim::Terrain::flat({table41_soil()}), spec);
  vehicle::DrawbarSpec d;
  d.kind = vehicle::DrawbarKind::constant;
  d.pull_N = 40.0e3;  // far above the rear tyres' gross traction (about 12 kN)
  rig.tractor->set_drawbar(d);
  vehicle::TractorControls c;
  c.drive.gear = 4;
  c.drive.throttle = 1.0;
  rig.run(2.0, c);  // the clutch bites and the tractor lurches against the load
  double max_speed = 0.0;
  rig.run(8.0, c, [&](const vehicle::Tractor& t) { max_speed = std::max(max_speed, std::abs(t.forward_speed_mps())); });
  const vehicle::Tractor& t = *rig.tractor;
  ASSERT_FALSE(t.stopped());
  EXPECT_EQ(t.events().count(sim::EventKind::numerical_trouble), 0u);
  EXPECT_LT(max_speed, 0.02);  // stalled: the load holds it (m/s, a tenth of walking pace)
  for (vehicle::Wheel i : {vehicle::Wheel::rear_left, vehicle::Wheel::rear_right}) {
    const double s = t.wheel(i).forces().slip;
    record(std::string("spin, wheel ") + vehicle::name(i), "slip %.5f, omega %.3f rad/s", s, t.wheel_speed_radps(i));
    EXPECT_GT(s, 0.98);
    EXPECT_LE(s, 1.0);
    EXPECT_GT(t.wheel_speed_radps(i), 1.0);  // spinning, rad/s
  }
  EXPECT_TRUE(std::isfinite(t.driveline().state().engine_speed_radps));
}
