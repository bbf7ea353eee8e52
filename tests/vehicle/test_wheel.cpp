// The wheel names (vehicle/wheel.h): the order the outputs depend on, the axle and side of each
// wheel, and the event numbers.
#include "vehicle/wheel.h"

#include <gtest/gtest.h>

#include <string>

using namespace offroad::vehicle;

// The time series' wheel columns and the summary's event wheels are written in this order and
// with these names; a change here would change every shipped output.
TEST(Wheel, AllWheelsRunFrontLeftFrontRightRearLeftRearRightWithTheOutputsNames) {
  const char* expected[] = {"fl", "fr", "rl", "rr"};
  for (std::size_t k = 0; k < all_wheels.size(); ++k) {
    EXPECT_EQ(index(all_wheels[k]), k);
    EXPECT_EQ(std::string(name(all_wheels[k])), expected[k]);
  }
  EXPECT_EQ(std::string(label(Wheel::rear_right)), "rear right");
}

TEST(Wheel, EachWheelKnowsItsAxleAndSide) {
  static_assert(is_front(Wheel::front_left) && is_front(Wheel::front_right));
  static_assert(!is_front(Wheel::rear_left) && !is_front(Wheel::rear_right));
  static_assert(is_left(Wheel::front_left) && is_left(Wheel::rear_left));
  static_assert(!is_left(Wheel::front_right) && !is_left(Wheel::rear_right));
  for (Axle a : all_axles) {
    EXPECT_EQ(axle_of(left_wheel(a)), a);
    EXPECT_EQ(axle_of(right_wheel(a)), a);
    EXPECT_TRUE(is_left(left_wheel(a)));
    EXPECT_FALSE(is_left(right_wheel(a)));
  }
}

TEST(Wheel, EventNumbersRoundTripAndNoneIsNoWheel) {
  for (Wheel w : all_wheels) EXPECT_EQ(event_wheel(event_number(w)), w);
  EXPECT_FALSE(event_wheel(-1).has_value());  // an event about the whole tractor
  EXPECT_FALSE(event_wheel(4).has_value());
}

TEST(Wheel, PerWheelIsIndexedByWheelInTheOrderOfAllWheels) {
  PerWheel<int> n{};
  for (Wheel w : all_wheels) n[w] = static_cast<int>(index(w)) * 10;
  int expected = 0;
  for (int v : n) {
    EXPECT_EQ(v, expected);
    expected += 10;
  }
  EXPECT_EQ(n[Wheel::rear_left], 20);
}
