// Straight-line pull on the Table 4.1 soil. The expected state comes from the tyre models alone,
// evaluated directly (not through the vehicle): a towed front wheel runs where its model's axle
// torque is zero, and there its net Fx is minus its rolling resistance; the rear wheels must then
// deliver the pull plus that, and run at the slip where the rear model's net Fx is their share.
// Run with the extended model at every wheel and with the DEFAULT tyres (the spoke model,
// tabulated as the tractor uses it).
#include <gtest/gtest.h>

#include "tyre/root_find.h"
#include "tyre/slip_kinematics.h"
#include "tests/support/towed.h"
#include "vehicle_test_support.h"

using namespace offroad;
using namespace offroad::test;

namespace {

// The slip at which the model's net Fx at load fz equals `fx` (bisection: Fx rises with s).
double slip_for_net_fx(const tyre::TyreModel& m, double fz, double fx) {
  auto residual = [&](double s) { return m.evaluate({s, 0.0, fz, 1.0}).fx_N.value() - fx; };
  const tyre::RootResult root = tyre::bisect(residual, -0.5, 0.95, 1e-10, 200);
  EXPECT_TRUE(root.converged);
  return root.x;
}

void expect_pull_balance(const vehicle::TractorSpec& spec, double pull_N) {
  Rig rig(sim::Terrain::flat({table41_soil()}), spec, vehicle::Placement{0, 0, 0, 1.0});
  rig.run(15.0, constant_pull(*rig.tractor, pull_N));
  ASSERT_FALSE(rig.tractor->stopped());
  const vehicle::Tractor& t = *rig.tractor;
  EXPECT_GT(t.forward_speed_mps(), 0.5);
  EXPECT_NEAR(-t.drawbar_force_N(), pull_N, 1e-6 * pull_N);  // moving well above the hold speed

  // The force balance along the track: the four net Fx carry the pull (0.5 %: what is left of the
  // transients after 15 s).
  double sum_fx = 0.0;
  for (vehicle::Wheel w : vehicle::all_wheels) sum_fx += t.wheel(w).forces().force_tyre_frame.x();
  EXPECT_NEAR(sum_fx, pull_N, 0.005 * pull_N);

  // Towed front wheels, from the front model alone at the measured loads.
  double front_fx_expected = 0.0;
  for (vehicle::Wheel w : {vehicle::Wheel::front_left, vehicle::Wheel::front_right}) {
    const vehicle::WheelForces& f = t.wheel(w).forces();
    const tyre::TyreModel& m = t.direct_model(vehicle::Axle::front, 0);
    const double fz = f.force_tyre_frame.z();
    const double s0 = towed_slip(m, fz);
    const double fx0 = m.evaluate({s0, 0.0, fz, 1.0}).fx_N.value();
    front_fx_expected += fx0;
    // A towed wheel on soft soil: its net force drags (the compaction resistance), near the
    // free-rolling slip of its carcass, delta/(3R) against the unloaded radius of eq. 4.8 (0 for a
    // model without a carcass; tests/tyre SpokeAxleTorque.*).
    EXPECT_LT(fx0, 0.0);
    const double delta = m.evaluate({s0, 0.0, fz, 1.0}).tyre_deflection_m.value_or(0.0);
    EXPECT_NEAR(s0, delta / (3.0 * t.wheel(w).params().unloaded_radius_m), 0.02);
    // 5 % of the rolling resistance plus 2 N: the tyre map's error near free rolling.
    EXPECT_NEAR(f.force_tyre_frame.x(), fx0, 0.05 * std::abs(fx0) + 2.0) << "wheel " << vehicle::name(w);
  }
  // Driven rear wheels: their share of the pull plus the front wheels' drag, at the rear model's slip.
  for (vehicle::Wheel w : {vehicle::Wheel::rear_left, vehicle::Wheel::rear_right}) {
    const vehicle::WheelForces& f = t.wheel(w).forces();
    // eq. 4.8 at the unloaded radius, the models' (the vehicle's own slip is at the free-rolling one)
    const double omega_r = t.wheel_speed_radps(w) * t.wheel(w).params().unloaded_radius_m;
    const double slip = 1.0 - f.forward_speed_mps / omega_r;
    const double share = 0.5 * (pull_N - front_fx_expected);
    const double expected = slip_for_net_fx(t.direct_model(vehicle::Axle::rear, 0), f.force_tyre_frame.z(), share);
    // 3 %: the requirement's 2 % plus the map's error
    EXPECT_NEAR(slip, expected, 0.03 * expected) << "wheel " << vehicle::name(w);
  }
}

}  // namespace

TEST(DrawbarPull, ExtendedTyresBalancePullAndRollingResistanceAtTheModelsSlip) {
  expect_pull_balance(spec_with_model("extended"), 6.0e3);
}

TEST(DrawbarPull, DefaultTyresBalancePullAndRollingResistanceAtTheModelsSlip) {
  expect_pull_balance(default_tractor().tractor, 6.0e3);
}

// The vehicle's slip is against the tyre's free-rolling radius on a hard surface (the reference of
// the travel reduction, ASAE S296), so a towed front wheel rolling on concrete reads s = 0. On the
// loam it reads the spoke model's own zero-torque slip taken to that radius: +0.008, not the small
// skid measured on real towed wheels (docs/models.md section 11, "Slip and the free-rolling
// radius"). The expected values are the tyre model's zero-torque slips, evaluated directly.
TEST(DrawbarPull, ATowedWheelReadsZeroSlipOnConcreteAndItsModelsOnTheLoam) {
  const vehicle::TractorSpec spec = default_tractor().tractor;
  for (bool loam : {false, true}) {
    const tyre::Soil soil = loam ? table41_soil() : hard_soil(0.8);
    Rig rig(sim::Terrain::flat({soil}), spec, vehicle::Placement{0, 0, 0, 1.0});
    rig.run(10.0, constant_pull(*rig.tractor, 1.0e3));
    const vehicle::Tractor& t = *rig.tractor;
    ASSERT_FALSE(t.stopped());
    const vehicle::WheelForces& f = t.wheel(vehicle::Wheel::front_left).forces();
    const double s0 = towed_slip(t.direct_model(vehicle::Axle::front, 0), f.force_tyre_frame.z());  // against R
    const vehicle::WheelGroundParams& p = t.wheel(vehicle::Wheel::front_left).params();
    const double expected = tyre::slip_at_radius(s0, p.unloaded_radius_m, p.rolling_radius_m);
    EXPECT_NEAR(f.slip, expected, 1e-3) << (loam ? "loam" : "concrete");
    EXPECT_NEAR(f.slip, 0.0, loam ? 0.02 : 1e-3) << (loam ? "loam" : "concrete");
  }
}
