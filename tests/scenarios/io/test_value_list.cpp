#include "scenarios/io/value_list.h"

#include <gtest/gtest.h>

#include <numbers>

#include "scenarios/io/yaml_reader.h"

using namespace offroad::scenarios;

TEST(ValueList, CommaListWithUnits) {
  const auto v = parse_value_list("--load", "2kN,5.2 kN,8000", dim::force);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_DOUBLE_EQ(v[0], 2000.0);
  EXPECT_DOUBLE_EQ(v[1], 5200.0);
  EXPECT_DOUBLE_EQ(v[2], 8000.0 * 1000.0);  // a bare element takes the unit written elsewhere in the list
}

TEST(ValueList, RangeIncludesItsEnd) {
  const auto v = parse_value_list("--alpha", "0:45:5 deg", dim::angle);
  ASSERT_EQ(v.size(), 10u);
  EXPECT_NEAR(v.back(), 45.0 * std::numbers::pi / 180.0, 1e-15);
  const auto s = parse_value_list("--slip", "-0.9:0.9:0.05", dim::none);
  EXPECT_EQ(s.size(), 37u);
}

TEST(ValueList, BadRanges) {
  EXPECT_THROW(parse_value_list("--slip", "0:1", dim::none), InputError);
  EXPECT_THROW(parse_value_list("--slip", "0:1:0", dim::none), InputError);
  EXPECT_THROW(parse_value_list("--slip", "1:0:0.1", dim::none), InputError);
  try {
    parse_value_list("--alpha", "0:45:5 m", dim::angle);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "offroad: error: --alpha = '0:45:5 m': unit is a length (m), expected an angle (rad) (values "
                           "with an optional unit of an angle (rad))");
  }
}

// A range is start + i step rounded to the decimals written: zero is exactly zero, and each value is
// the double nearest the decimal number it stands for (-0.6 + 6 x 0.1 is 1.1e-16 in binary).
TEST(ValueList, RangeValuesAreTheDecimalsTheyStandFor) {
  const auto s = parse_value_list("--slip", "-0.6:0.6:0.1", dim::none);
  ASSERT_EQ(s.size(), 13u);
  EXPECT_EQ(s[6], 0.0);
  EXPECT_EQ(s[0], -0.6);
  EXPECT_EQ(s[9], 0.3);
  EXPECT_EQ(s[12], 0.6);
  const auto small = parse_value_list("--slip", "0:0.01:2.5e-3", dim::none);
  ASSERT_EQ(small.size(), 5u);
  EXPECT_EQ(small[3], 0.0075);
  // In a unit: the numbers as written are rounded, then converted (3 deg is 3 x pi/180).
  const auto a = parse_value_list("--alpha", "-3:3:1.5deg", dim::angle);
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[2], 0.0);
  EXPECT_EQ(a[4], 3.0 * (std::numbers::pi / 180.0));
}
