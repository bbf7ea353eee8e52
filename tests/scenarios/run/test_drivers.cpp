#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/run/drivers.h"
#include "scenarios/spec/timeline.h"

using namespace offroad::scenarios;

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
