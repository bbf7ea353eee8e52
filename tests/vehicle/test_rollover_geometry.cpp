// The geometry a rollover needs: a wheel's contact at extreme camber (finite, or out of contact
// beyond 80 deg) and the hull's points where the tractor file puts them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "vehicle/wheel_ground.h"
#include "vehicle_test_support.h"

using namespace offroad;
using namespace offroad::test;

namespace {

// A wheel of radius r whose plane leans `camber` from the vertical over level ground (the axle
// tilted by the same angle from horizontal), its centre at height h.
vehicle::ContactGeometry cambered(double camber, double r, double h) {
  sim::GroundPoint ground;
  ground.height_m = 0.0;
  ground.normal_world = Eigen::Vector3d::UnitZ();
  ground.soil = 0;
  const Eigen::Vector3d axle(0.0, std::cos(camber), std::sin(camber));
  return vehicle::contact_geometry(Eigen::Vector3d(1.0, 2.0, h), axle, r, ground);
}

}  // namespace

TEST(RolloverGeometry, ACamberedWheelTouchesAtItsDiscsLowestPointUpToEightyDegrees) {
  constexpr double r = 0.8;
  for (double camber_deg : {0.0, 30.0, 60.0, 75.0, 79.0}) {
    const double c = camber_deg * kDeg;
    // The disc's lowest point is r cos(camber) below its centre: 1 cm of penetration.
    const double h = r * std::cos(c) - 0.01;
    const vehicle::ContactGeometry g = cambered(c, r, h);
    EXPECT_TRUE(g.in_contact) << camber_deg;
    EXPECT_NEAR(g.penetration_m, 0.01, 1e-12) << camber_deg;
    // Its place: the disc's lowest point, r sin(camber) to the side the axle's left end rises
    // towards (w = n - (n.a) a points to the other).
    EXPECT_NEAR(g.point_world.y(), 2.0 + r * std::sin(c), 1e-9) << camber_deg;
    EXPECT_NEAR(g.point_world.z(), 0.0, 1e-12) << camber_deg;
    EXPECT_TRUE(g.point_world.allFinite() && g.frame.x_world.allFinite() && g.frame.y_world.allFinite());
  }
}

TEST(RolloverGeometry, BeyondEightyDegreesOfCamberAWheelIsOutOfContactWithFiniteNumbers) {
  constexpr double r = 0.8;
  for (double camber_deg : {81.0, 85.0, 89.9, 90.0}) {
    const double c = camber_deg * kDeg;
    // The centre 1 cm below the ground: a disc nearly flat would be pressed into it, and still it
    // carries nothing (a tyre on its sidewall).
    const vehicle::ContactGeometry g = cambered(c, r, -0.01);
    EXPECT_FALSE(g.in_contact) << camber_deg;
    EXPECT_NEAR(g.penetration_m, 0.01, 1e-12) << camber_deg;  // minus the centre's height
  }
}

TEST(RolloverGeometry, TheHullPointsStandWhereTheTractorFilePutsThem) {
  vehicle::TractorSpec spec = spec_with_model("jurkat-brady");
  spec.hull.rops = {-0.4, 1.1, 2.5};
  Rig rig(sim::Terrain::flat({hard_soil(0.8)}), spec, vehicle::Placement{3.0, -1.0, 0.0, 0.0});
  const vehicle::Tractor& t = *rig.tractor;
  const vehicle::HullPoint* parts[3] = {&spec.hull.bonnet, &spec.hull.mudguards, &spec.hull.rops};
  for (int k = 0; k < vehicle::Tractor::kHullPoints; ++k) {
    const vehicle::HullPoint& p = *parts[k / 2];
    const double side = k % 2 == 0 ? 1.0 : -1.0;  // left first
    const Eigen::Vector3d q = t.hull_point_world(k);
    // The vehicle frame on level ground at the placement; the static start lowers the chassis by
    // the tyres' deflection at their loads from the ride height the frame was laid out at, and
    // pitches it by the difference of the two axles': a few mm at these distances.
    EXPECT_NEAR(q.x(), 3.0 + p.x_m, 0.01) << vehicle::Tractor::kHullPartNames[k];
    EXPECT_NEAR(q.y(), -1.0 + 0.5 * side * p.width_m, 0.01) << vehicle::Tractor::kHullPartNames[k];
    EXPECT_NEAR(q.z(), p.height_m, 0.02) << vehicle::Tractor::kHullPartNames[k];
  }
  EXPECT_EQ(vehicle::Tractor::kHullPartNames[4], "ROPS top left");
  // Standing, no point is on the ground: the run goes on.
  vehicle::TractorControls parked;
  parked.drive.parking_brake = true;
  EXPECT_EQ(rig.run(0.5, parked), static_cast<int>(std::lround(0.5 / rig.world.step_s())));
  EXPECT_EQ(t.events().count(sim::EventKind::frame_ground_contact), 0u);
}

TEST(RolloverGeometry, TippedOverSidewaysTheTractorStopsOnItsDownhillMudguard) {
  // Gravity tilted as on a tilt table (downhill -y) at 10 deg/s to 70 deg, then held: the tractor
  // rolls over to its right. Rolling about the right wheels' contacts, the right mudguard top
  // (over the right rear wheel's centre plane) meets the ground at 90 deg of roll, the ROPS top
  // corner 0.3 m further in at 90 + atan(0.3 / 2.45) = 97 deg, the bonnet corner (0.35 m in from
  // the front wheel, 1.35 m up) at about 104 deg: the mudguard first. The right wheels leave the
  // ground at 80 deg of camber; the chassis falls the last few degrees.
  Rig rig(sim::Terrain::flat({hard_soil(1.0)}), spec_with_model("jurkat-brady"));
  vehicle::TractorControls parked;
  parked.drive.parking_brake = true;
  rig.run(1.0, parked);
  double beta = 0.0;
  while (beta < 70.0 && !rig.tractor->stopped()) {
    beta = std::min(70.0, beta + 10.0 * rig.world.step_s());
    rig.world.set_gravity(Eigen::Vector3d(0.0, -9.81 * std::sin(beta * kDeg), -9.81 * std::cos(beta * kDeg)));
    rig.tractor->step(parked);
  }
  rig.run(10.0, parked);
  ASSERT_TRUE(rig.tractor->stopped());
  const sim::EventLog& log = rig.tractor->events();
  const sim::RunEvent* contact = log.first(sim::EventKind::frame_ground_contact);
  ASSERT_NE(contact, nullptr);
  EXPECT_EQ(contact->what, "mudguard right");
  EXPECT_EQ(log.count(sim::EventKind::numerical_trouble), 0u);
  // The roll against the ground (level) when it touched: about the 90 deg of the rigid roll.
  const Eigen::Matrix3d r = rig.tractor->rotation();
  const double roll_deg = std::atan2(r(2, 1), r(2, 2)) / kDeg;
  record("tipped over", "first ground contact: %s at %.1f deg of roll, %.4f m deep", std::string(contact->what).c_str(),
         roll_deg, contact->value);
  EXPECT_GT(roll_deg, 80.0);
  EXPECT_LT(roll_deg, 97.0);
  EXPECT_TRUE(rig.tractor->position().allFinite());
}
