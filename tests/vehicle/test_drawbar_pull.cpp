// Straight-line pull on the Table 4.1 soil with the extended model: at steady state the summed
// rear Fx equals the drawbar pull plus the rolling resistance of all four wheels, and the rear
// slip is the slip at which the model gives that force at that load.
#include <gtest/gtest.h>

#include "tyre/root_find.h"
#include "vehicle_test_support.h"

using namespace offroad;
using namespace offroad::test;

TEST(DrawbarPull, RearTractionBalancesPullAndRollingResistanceAtTheModelsSlip) {
  Rig rig(sim::Terrain::flat({tyre::Soil{}}), spec_with_model("extended"), vehicle::Placement{0, 0, 0, 1.0});
  vehicle::DrawbarSpec d;
  d.kind = vehicle::DrawbarKind::constant;
  d.pull_N = 6.0e3;
  rig.tractor->set_drawbar(d);
  vehicle::TractorControls c;
  c.drive.gear = 3;
  c.drive.throttle = 1.0;
  rig.run(15.0, c);
  ASSERT_FALSE(rig.tractor->stopped());
  const vehicle::Tractor& t = *rig.tractor;
  double rear_fx = 0.0, rolling = 0.0;
  for (int i = 0; i < 4; ++i) rolling += -t.wheel(i).forces().rolling_resistance_N;
  for (int i = 2; i < 4; ++i) rear_fx += t.wheel(i).forces().force_tyre_frame.x();
  const double front_fx = t.wheel(0).forces().force_tyre_frame.x() + t.wheel(1).forces().force_tyre_frame.x();
  std::printf("pull: rear Fx %.1f N, pull %.1f N, rolling resistance %.1f N, front Fx %.2f N, speed %.3f m/s\n",
              rear_fx, -t.drawbar_force_N(), rolling, front_fx, t.forward_speed_mps());
  EXPECT_GT(t.forward_speed_mps(), 0.5);
  EXPECT_NEAR(-t.drawbar_force_N(), d.pull_N, 1e-6 * d.pull_N);  // moving well above the hold speed
  // 1 %: what is left of the transients after 15 s, plus the front tyres' small Fx.
  EXPECT_NEAR(rear_fx, d.pull_N + rolling, 0.01 * (d.pull_N + rolling));

  for (int i = 2; i < 4; ++i) {
    const vehicle::WheelForces& f = t.wheel(i).forces();
    const double omega_r = t.wheel_speed_radps(i) * t.wheel(i).params().rolling_radius_m;
    const double slip = 1.0 - f.forward_speed_mps / omega_r;  // eq. 4.8
    const double fz = f.force_tyre_frame.z();
    const double fx = f.force_tyre_frame.x();
    const tyre::TyreModel& m = t.direct_model(1, 0);
    auto residual = [&](double s) { return m.evaluate({s, 0.0, fz, 1.0}).fx_N.value() - fx; };
    const tyre::RootResult root = tyre::bisect(residual, 0.0, 0.95, 1e-9, 200);
    ASSERT_TRUE(root.converged);
    std::printf("  wheel %d: slip %.5f, model's slip for Fx %.1f N at Fz %.1f N: %.5f\n", i, slip, fx, fz, root.x);
    EXPECT_NEAR(slip, root.x, 0.02 * root.x);  // 2 %, the requirement
  }
}
