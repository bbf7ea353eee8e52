#include "sim/contact_frame.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using offroad::sim::make_contact_frame;
using offroad::sim::slip_angle_rad;
using offroad::sim::tyre_to_world;
using offroad::sim::world_to_tyre;

namespace {
constexpr double kTight = 1e-12;  // unit vectors and rotations: rounding only
}

TEST(ContactFrame, FlatGroundWheelPointingAlongWorldXIsTheIdentity) {
  const auto f = make_contact_frame({0, 0, 1}, {0, 1, 0});
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR((f->x_world - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, kTight);
  EXPECT_NEAR((f->y_world - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, kTight);
  EXPECT_NEAR((f->z_world - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, kTight);
}

TEST(ContactFrame, IsRightHandedOnAnInclinedPlane) {
  // 15 deg sideslope rising towards +y; axle tilted with the ground.
  const double beta = 15.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d normal(0, -std::sin(beta), std::cos(beta));
  const Eigen::Vector3d axle(0, std::cos(beta), std::sin(beta));
  const auto f = make_contact_frame(normal, axle);
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->x_world.cross(f->y_world).dot(f->z_world), 1.0, kTight);
  EXPECT_NEAR(f->x_world.dot(normal), 0.0, kTight);  // forward lies in the ground plane
  EXPECT_NEAR((f->y_world - axle).norm(), 0.0, kTight);
}

TEST(ContactFrame, RoundTripsVectors) {
  const auto f = make_contact_frame(Eigen::Vector3d(0.1, -0.2, 1.0), Eigen::Vector3d(-0.3, 1.0, 0.05));
  ASSERT_TRUE(f.has_value());
  const Eigen::Vector3d v(1.5, -2.0, 0.25);
  EXPECT_NEAR((world_to_tyre(*f, tyre_to_world(*f, v)) - v).norm(), 0.0, 1e-12);
}

TEST(ContactFrame, SlipAngleIsPositiveWhenTheContactMovesRightOfTheWheelPlane) {
  const auto f = make_contact_frame({0, 0, 1}, {0, 1, 0});
  ASSERT_TRUE(f.has_value());
  // Moving forward and to the right (-y): alpha > 0, and a tyre force Fy > 0 (to the left)
  // opposes that sideways motion.
  const double a = slip_angle_rad(*f, Eigen::Vector3d(1.0, -std::tan(0.1), 0.0));
  EXPECT_NEAR(a, 0.1, kTight);
  const Eigen::Vector3d force_world = tyre_to_world(*f, Eigen::Vector3d(0, 100.0, 0));
  EXPECT_LT(force_world.dot(Eigen::Vector3d(1.0, -std::tan(0.1), 0.0)), 0.0);
  // Reversing keeps the sign: measured against |v_x|.
  EXPECT_NEAR(slip_angle_rad(*f, Eigen::Vector3d(-1.0, -std::tan(0.1), 0.0)), 0.1, kTight);
}

TEST(ContactFrame, WheelLyingFlatHasNoFrame) {
  EXPECT_FALSE(make_contact_frame({0, 0, 1}, {0, 0, 1}).has_value());
}
