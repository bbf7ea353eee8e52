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
  for (int i = 0; i < 4; ++i) {
    const double expected = i < 2 ? front_each : rear_each;
    EXPECT_NEAR(rig.tractor->wheel(i).forces().force_tyre_frame.z(), expected, kTolerance * expected) << "wheel " << i;
  }
  EXPECT_TRUE(rig.tractor->events().events().empty());
}

}  // namespace

TEST(StaticLoads, FlatHardGroundGivesTheStaticAxleSplit) { check_static_split("jurkat-brady", hard_soil(0.8)); }

TEST(StaticLoads, FlatSoilGivesTheStaticAxleSplit) { check_static_split("extended", tyre::Soil{}); }

TEST(StaticLoads, EachFrontTyreCarriesTheTable41Load) {
  // The default tractor was laid out so that each front tyre carries Table 4.1's 5.2 kN.
  const vehicle::TractorSpec& s = default_tractor().tractor;
  EXPECT_NEAR(0.5 * s.mass_kg * 9.81 * s.cg_ahead_of_rear_axle_m / s.wheelbase_m, 5.2e3, 5.0);  // 0.1 %
}
