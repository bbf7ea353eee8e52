#include "tyre/slip_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

using offroad::tyre::kinematic_gradient;

namespace {
constexpr double kTight = 1e-15;  // formulas of two operations: rounding only
}

TEST(SlipKinematics, TractionIsEq46And47) {
  const auto g = kinematic_gradient(0.2, 0.3);
  EXPECT_NEAR(g.gx, 0.2, kTight);
  EXPECT_NEAR(g.gy, 0.8 * std::tan(0.3), kTight);
  EXPECT_FALSE(g.locked);
}

TEST(SlipKinematics, BrakingIsEq44And45WithTheSkidAsAMagnitude) {
  const auto g = kinematic_gradient(-0.5, 0.3);
  EXPECT_NEAR(g.gx, -1.0, kTight);
  EXPECT_NEAR(g.gy, std::tan(0.3) / 0.5, kTight);
}

TEST(SlipKinematics, BrakingGradientIsTheSlidingOfATreadPoint) {
  // U = 1 m/s, omega R = 0.6 m/s: skid s = (omega R - U)/U = -0.4 (eq. 4.9). A tread point needs
  // x/(omega R) seconds to travel x through the patch, sliding back at U - omega R meanwhile, and
  // sideways at U tan(alpha).
  const double u = 1.0, omega_r = 0.6, alpha = 0.2, x = 0.1;
  const double s = (omega_r - u) / u;
  const double time = x / omega_r;
  const auto g = kinematic_gradient(s, alpha);
  EXPECT_NEAR(g.gx * x, -(u - omega_r) * time, 1e-15);
  EXPECT_NEAR(g.gy * x, u * std::tan(alpha) * time, 1e-15);
}

TEST(SlipKinematics, TractionGradientIsTheSlidingOfATreadPoint) {
  // Driving: s = 1 - U/(omega R) (eq. 4.8). U = 0.8, omega R = 1: s = 0.2.
  const double u = 0.8, omega_r = 1.0, alpha = 0.2, x = 0.1;
  const double s = 1.0 - u / omega_r;
  const double time = x / omega_r;
  const auto g = kinematic_gradient(s, alpha);
  EXPECT_NEAR(g.gx * x, (omega_r - u) * time, 1e-15);
  EXPECT_NEAR(g.gy * x, u * std::tan(alpha) * time, 1e-15);
}

TEST(SlipKinematics, ContinuousAtZeroSlipAndLockedAtMinusOne) {
  const auto a = kinematic_gradient(1e-12, 0.1);
  const auto b = kinematic_gradient(-1e-12, 0.1);
  EXPECT_NEAR(a.gx, b.gx, 1e-11);
  EXPECT_NEAR(a.gy, b.gy, 1e-11);
  const auto locked = kinematic_gradient(-1.0, 0.1);
  EXPECT_TRUE(locked.locked);
  EXPECT_EQ(locked.gx, -1.0);
  EXPECT_NEAR(locked.gy, std::tan(0.1), kTight);
}

TEST(SlipKinematics, SpinningOnTheSpotIsFinite) {
  const auto g = kinematic_gradient(1.0, 0.0);
  EXPECT_EQ(g.gx, 1.0);
  EXPECT_EQ(g.gy, 0.0);
}

// The same motion's slip against another radius: from omega and U directly (eq. 4.8 driving,
// 4.9 braking), for driving, braking and the free-rolling point of one radius.
TEST(SlipKinematics, SlipAtAnotherRadiusIsTheSameMotionsSlip) {
  const double r_e = 0.406, r = 0.42, u = 3.0;
  // 7.25: driving at r, braking at r_e (between U/r = 7.14 and U/r_e = 7.39 rad/s).
  for (double omega : {0.0, 5.0, 7.0, 7.25, u / r_e, 7.5, 9.0, 30.0}) {
    auto slip = [&](double radius) {  // eq. 4.8 / 4.9 from the motion itself
      const double v = omega * radius;
      return v >= u ? 1.0 - u / v : v / u - 1.0;
    };
    EXPECT_NEAR(offroad::tyre::slip_at_radius(slip(r_e), r_e, r), slip(r), 1e-14) << "omega " << omega;
    EXPECT_NEAR(offroad::tyre::slip_at_radius(slip(r), r, r_e), slip(r_e), 1e-14) << "omega " << omega;
  }
  EXPECT_NEAR(offroad::tyre::slip_at_radius(0.0, r_e, r), 1.0 - r_e / r, 1e-15);  // free rolling at r_e
  EXPECT_EQ(offroad::tyre::slip_at_radius(-1.0, r_e, r), -1.0);                     // locked at any radius
  EXPECT_EQ(offroad::tyre::slip_at_radius(1.0, r_e, r), 1.0);                       // spinning on the spot
}
