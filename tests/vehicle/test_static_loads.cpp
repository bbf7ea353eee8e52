// Static wheel loads on flat ground against the static axle split of the centre of mass.
#include <gtest/gtest.h>

#include "vehicle_test_support.h"

using namespace offroad;
using namespace offroad::test;

namespace {

void check_static_split(const std::string& model, const tyre::Soil& soil) {
  Rig rig(sim::Terrain::flat({soil}), spec_with_model(model));
  vehicle::TractorControls parked;
  parked.drive.parking_brake = true;
  rig.run(4.0, parked);  // settle: the bounce and pitch modes (1-3 Hz, 15 % damping) die out in 4 s
  const vehicle::TractorSpec& s = rig.tractor->spec();
  const double weight = s.mass_kg * 9.81;
  const double front_each = 0.5 * weight * s.cg_ahead_of_rear_axle_m / s.wheelbase_m;
  const double rear_each = 0.5 * weight * (s.wheelbase_m - s.cg_ahead_of_rear_axle_m) / s.wheelbase_m;
  constexpr double kTolerance = 0.01;  // 1 %, the requirement
  for (vehicle::Wheel i : vehicle::all_wheels) {
    const double expected = is_front(i) ? front_each : rear_each;
    EXPECT_NEAR(rig.tractor->wheel(i).forces().force_tyre_frame.z(), expected, kTolerance * expected)
        << "wheel " << vehicle::name(i);
  }
  EXPECT_TRUE(rig.tractor->events().events().empty());
}

}  // namespace

TEST(StaticLoads, FlatHardGroundGivesTheStaticAxleSplit) { check_static_split("jurkat-brady", hard_soil(0.8)); }

TEST(StaticLoads, FlatSoilGivesTheStaticAxleSplit) { check_static_split("extended", table41_soil()); }

TEST(StaticLoads, EachFrontTyreCarriesTheTable41Load) {
  // The default tractor was laid out so that each front tyre carries Table 4.1's 5.2 kN.
  const vehicle::TractorSpec& s = default_tractor().tractor;
  EXPECT_NEAR(0.5 * s.mass_kg * 9.81 * s.cg_ahead_of_rear_axle_m / s.wheelbase_m, 5.2e3, 5.0);  // 0.1 %
}

// One source for the tyre's vertical stiffness (issue 9, item 2): with the default (spoke) tyres
// each wheel stands at the penetration its own tyre model gives for its load, the carcass's
// deflection plus the sinkage, evaluated directly (not through the vehicle's load table); and on
// concrete at its rated load that is the tyre file's deflection (tests/scenarios ShippedFiles.*).
TEST(StaticLoads, TheDefaultTyresStandAtTheirModelsDeflection) {
  for (const tyre::Soil& soil : {hard_soil(0.8), table41_soil()}) {
    Rig rig(sim::Terrain::flat({soil}), default_tractor().tractor);
    vehicle::TractorControls parked;
    parked.drive.parking_brake = true;
    rig.run(4.0, parked);
    for (vehicle::Wheel i : vehicle::all_wheels) {
      const vehicle::WheelGround& w = rig.tractor->wheel(i);
      const double load = w.forces().force_tyre_frame.z();
      const tyre::TyreForces f = rig.tractor->direct_model(axle_of(i), 0).evaluate({0.0, 0.0, load, 1.0});
      ASSERT_TRUE(f.tyre_deflection_m.has_value());
      const double expected = *f.tyre_deflection_m + f.sinkage_m.value_or(0.0);
      // 2 %: the vehicle's table interpolates the model over 64 loads.
      EXPECT_NEAR(w.geometry().penetration_m, expected, 0.02 * expected) << soil.name << " wheel " << vehicle::name(i);
    }
  }
}
