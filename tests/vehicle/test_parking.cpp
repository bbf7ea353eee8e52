// A tractor parked on a 15 deg slope with the parking brake holds: facing up, down and across,
// it creeps less than 1 cm in 10 s once it has settled on its tyre deflections.
#include <gtest/gtest.h>

#include "vehicle_test_support.h"

using namespace offroad;
using namespace offroad::test;

namespace {

// Creep of the whole tractor's centre of mass over 10 s after a 3 s settle. The settle itself
// moves the tractor by the deflection that carries the slope load (u = F sigma / C_s, about 1-4 cm).
double creep_m(double heading_rad, const std::string& model, const tyre::Soil& soil) {
  // The slope rises towards +x.
  Rig rig(sim::Terrain::plane({soil}, 15.0 * kDeg, 0.0), spec_with_model(model), vehicle::Placement{0, 0, heading_rad, 0});
  vehicle::TractorControls parked;
  parked.drive.parking_brake = true;
  rig.run(3.0, parked);
  const Eigen::Vector3d start = rig.tractor->cg_position();
  rig.run(10.0, parked);
  EXPECT_FALSE(rig.tractor->stopped());
  EXPECT_EQ(rig.tractor->events().total(), 0u);
  return (rig.tractor->cg_position() - start).norm();
}

constexpr double kCreepLimit = 0.01;  // m in 10 s, the requirement

}  // namespace

TEST(Parking, HoldsFacingUpAFifteenDegreeSlope) { EXPECT_LT(creep_m(0.0, "jurkat-brady", hard_soil(0.8)), kCreepLimit); }
TEST(Parking, HoldsFacingDownAFifteenDegreeSlope) { EXPECT_LT(creep_m(std::numbers::pi, "jurkat-brady", hard_soil(0.8)), kCreepLimit); }
TEST(Parking, HoldsAcrossAFifteenDegreeSlope) { EXPECT_LT(creep_m(0.5 * std::numbers::pi, "jurkat-brady", hard_soil(0.8)), kCreepLimit); }
TEST(Parking, HoldsAcrossTheSlopeOnTheTable41Soil) { EXPECT_LT(creep_m(-0.5 * std::numbers::pi, "extended", table41_soil()), kCreepLimit); }
TEST(Parking, HoldsFacingDownOnTheTable41Soil) { EXPECT_LT(creep_m(std::numbers::pi, "extended", table41_soil()), kCreepLimit); }
