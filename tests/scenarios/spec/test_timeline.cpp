#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/run/drivers.h"
#include "scenarios/spec/timeline.h"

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
