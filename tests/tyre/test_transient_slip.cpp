// The transient slip states of tyre/transient_slip.h: steady states are the seed's definitions,
// the lag runs in distance (eq. 2.13), and at standstill the states hold (a spring).
#include "tyre/transient_slip.h"

#include <gtest/gtest.h>

#include <cmath>

using offroad::tyre::ContactMotion;
using offroad::tyre::TransientSlip;

namespace {
constexpr double kTight = 1e-12;
// Runs a motion for `seconds` at 1 ms steps.
TransientSlip settle(const ContactMotion& m, double seconds) {
  TransientSlip t;
  for (int i = 0; i < static_cast<int>(seconds * 1000); ++i) t.advance(m, 1e-3);
  return t;
}
}  // namespace

TEST(TransientSlip, SteadyStatesAreTheSeedsSlipDefinitions) {
  EXPECT_NEAR(TransientSlip::steady_slip({2.0, 0.0, 2.5}), 1.0 - 2.0 / 2.5, kTight);     // driving, eq. 4.8
  EXPECT_NEAR(TransientSlip::steady_slip({2.5, 0.0, 2.0}), (2.0 - 2.5) / 2.5, kTight);   // braking, eq. 4.9
  EXPECT_NEAR(TransientSlip::steady_slip({2.0, 0.0, 0.0}), -1.0, kTight);                // locked
  EXPECT_NEAR(TransientSlip::steady_slip({0.0, 0.0, 1.0}), 1.0, kTight);                 // spinning on the spot
  // The states converge to them: after 40 relaxation lengths of travel the lag is e^-40.
  for (const ContactMotion m : {ContactMotion{2.0, -0.2, 2.5}, ContactMotion{2.5, 0.3, 2.0}, ContactMotion{1.0, 0.0, 0.0},
                                ContactMotion{0.0, 0.0, 1.0}}) {
    const TransientSlip t = settle(m, 20.0);
    EXPECT_NEAR(t.slip(), TransientSlip::steady_slip(m), 1e-9);
    if (m.forward_speed_mps > 0.0) {
      EXPECT_NEAR(t.slip_angle_rad(), TransientSlip::steady_slip_angle_rad(m), 1e-9);
    }
  }
}

TEST(TransientSlip, LagsOverTheRelaxationLengthInDistanceNotTime) {
  // eq. 2.13: after travelling one relaxation length the state reaches 1 - 1/e of its steady value,
  // whatever the speed.
  for (double speed : {0.5, 2.0, 8.0}) {
    TransientSlip t;
    const ContactMotion m{speed, -speed * std::tan(0.05), speed};
    const double sigma = t.params().lateral_relaxation_length_m;
    const int steps = static_cast<int>(std::lround(sigma / speed / 1e-4));
    for (int i = 0; i < steps; ++i) t.advance(m, 1e-4);
    const double travelled = steps * 1e-4 * speed;
    EXPECT_NEAR(std::tan(t.slip_angle_rad()) / std::tan(0.05), 1.0 - std::exp(-travelled / sigma), 1e-9) << speed;
  }
}

TEST(TransientSlip, AtStandstillTheStatesHoldAndActAsASpring) {
  TransientSlip t;
  t.reset(-0.1, 0.05);
  const double u = t.deflection_x_m(), v = t.deflection_y_m();
  for (int i = 0; i < 10000; ++i) t.advance({0.0, 0.0, 0.0}, 1e-3);
  EXPECT_EQ(t.deflection_x_m(), u);
  EXPECT_EQ(t.deflection_y_m(), v);
  // A locked wheel pushed forward by 1 mm deflects by (very nearly) 1 mm the other way.
  TransientSlip s;
  for (int i = 0; i < 10; ++i) s.advance({0.1, 0.0, 0.0}, 1e-3);
  EXPECT_NEAR(s.deflection_x_m(), -1e-3, 1e-5);  // m; the relaxation over 1 mm of 0.21 m is 0.5 %
}

TEST(TransientSlip, StaysBoundedWhenTreadAndGroundRunOppositeWays) {
  const TransientSlip t = settle({-1.0, 3.0, 2.0}, 5.0);  // sliding backwards and sideways, wheel spinning forward
  EXPECT_LE(t.slip(), 1.0);
  EXPECT_GE(t.slip(), -1.0);
  EXPECT_LT(std::abs(t.slip_angle_rad()), 1.5707963267948966);
  EXPECT_TRUE(std::isfinite(t.slip_angle_rad()));
  EXPECT_EQ(TransientSlip::direction({-1.0, 0.0, -0.5}), -1.0);
}
