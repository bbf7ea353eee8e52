#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/drivers.h"
#include "scenarios/timeline.h"

using namespace offroad::scenarios;

TEST(Timeline, StepHoldsAndLinearInterpolates) {
  const Timeline step({{1.0, 2.0}, {3.0, 6.0}}, Timeline::Interpolation::step);
  EXPECT_EQ(step.at(0.0), 2.0);   // before the first keyframe: its value
  EXPECT_EQ(step.at(2.999), 2.0);
  EXPECT_EQ(step.at(3.0), 6.0);
  EXPECT_EQ(step.at(10.0), 6.0);  // after the last: its value
  const Timeline ramp({{1.0, 2.0}, {3.0, 6.0}}, Timeline::Interpolation::linear);
  EXPECT_DOUBLE_EQ(ramp.at(2.0), 4.0);
  EXPECT_DOUBLE_EQ(ramp.at(1.5), 3.0);
}

TEST(Timeline, ExceedsALevelFromTheFirstKeyframeAboveIt) {
  double from = -1.0;
  EXPECT_FALSE(Timeline().exceeds(0.5));
  EXPECT_FALSE(Timeline::constant(0.0).exceeds(0.5));
  EXPECT_TRUE(Timeline::constant(1.0).exceeds(0.5, &from));
  EXPECT_EQ(from, 0.0);
  const Timeline on_off({{0.0, 0.0}, {2.0, 1.0}, {5.0, 0.0}}, Timeline::Interpolation::step);
  EXPECT_TRUE(on_off.exceeds(0.5, &from));
  EXPECT_EQ(from, 2.0);
  // A linear ramp to exactly 0.5 never exceeds it.
  EXPECT_FALSE(Timeline({{0.0, 0.0}, {1.0, 0.5}}, Timeline::Interpolation::linear).exceeds(0.5));
}

TEST(SpeedController, ConvergesOnAFirstOrderPlantWithoutSteadyError) {
  // Plant: dv/dt = (4 u - 0.2 v), i.e. a full command gives 20 m/s in the end.
  SpeedController c({5.0, 0.4, 0.15, 0.0});
  double v = 0.0;
  for (int i = 0; i < 60000; ++i) {
    const double u = c.update(5.0, v, 1e-3);
    v += (4.0 * u - 0.2 * v) * 1e-3;
  }
  EXPECT_NEAR(v, 5.0, 1e-3);  // the integral removes the offset the plant's drag would leave
}

TEST(PathFollower, StraightPathIsHeldAndOffsetsAreSteeredBack) {
  PathFollower f({{0, 0}, {100, 0}}, {6.0, 2.3, 0.6});
  EXPECT_NEAR(f.steer({10, 0}, 0.0), 0.0, 1e-12);
  EXPECT_GT(f.steer({20, -1.0}, 0.0), 0.0);  // right of the path: steer left
  EXPECT_NEAR(f.cross_track_error({30, -1.0}), -1.0, 1e-12);
}

TEST(PathFollower, OnACircleItSteersTheCirclesCurvature) {
  // Pure pursuit on a circle of radius R, sitting on it and tangent to it: the goal point lies on
  // the same circle, so the commanded arc is the circle itself, steer = atan(L / R).
  const double r = 20.0;
  std::vector<Eigen::Vector2d> circle;
  for (int i = 0; i <= 2000; ++i) {
    const double a = -M_PI / 2 + 2 * M_PI * i / 2000;
    circle.push_back({r * std::cos(a), r + r * std::sin(a)});
  }
  PathFollower f(circle, {6.0, 2.3, 0.6});
  EXPECT_NEAR(f.steer({0, 0}, 0.0), std::atan(2.3 / r), 2e-4);  // polyline chords: 1e-4 rad
}
