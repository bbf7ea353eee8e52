#include "scenarios/io/units.h"

#include <gtest/gtest.h>

#include <numbers>

using namespace offroad::scenarios;

namespace {
constexpr double kRel = 1e-12;  // unit factors are exact decimal products
}

TEST(Units, BareNumberIsSi) {
  const Quantity q = parse_quantity("0.029");
  EXPECT_TRUE(q.bare);
  EXPECT_DOUBLE_EQ(q.value, 0.029);
  EXPECT_DOUBLE_EQ(parse_si("5200", dim::force), 5200.0);
}

TEST(Units, ConvertsTheSeedsUnits) {
  EXPECT_NEAR(parse_si("5.2 kN", dim::force), 5200.0, 5200.0 * kRel);
  EXPECT_NEAR(parse_si("4.0 kN/m^2", dim::pressure), 4000.0, 4000.0 * kRel);
  EXPECT_NEAR(parse_si("4kPa", dim::pressure), 4000.0, 4000.0 * kRel);
  EXPECT_NEAR(parse_si("29 deg", dim::angle), 29.0 * std::numbers::pi / 180.0, kRel);
  EXPECT_NEAR(parse_si("1515 kN/m^2.9", dim::force_per_length_pow(2.9)), 1515e3, 1515e3 * kRel);
  EXPECT_NEAR(parse_si("1.72 kN/m^(1.9)", dim::force_per_length_pow(1.9)), 1720.0, 1720.0 * kRel);
  EXPECT_NEAR(parse_si("2950 kN/m^3", dim::stress_per_length), 2950e3, 2950e3 * kRel);
  EXPECT_NEAR(parse_si("20 km/h", dim::speed), 20.0 / 3.6, kRel);
  EXPECT_NEAR(parse_si("10 %", dim::none), 0.1, kRel);
  EXPECT_NEAR(parse_si("64 1/m", dim::per_length), 64.0, kRel);
  EXPECT_NEAR(parse_si("64/m", dim::per_length), 64.0, kRel);
  EXPECT_NEAR(parse_si("530 kp", dim::force), 530.0 * 9.80665, kRel * 5300);
  EXPECT_NEAR(parse_si("2.9 cm", dim::length), 0.029, kRel);
}

TEST(Units, CentimetreModulusScalesWithItsExponent) {
  // 1 kN/cm^2 = 1e3 N / 1e-4 m^2 = 1e7 Pa
  EXPECT_NEAR(parse_si("1 kN/cm^2", dim::pressure), 1e7, 1e7 * kRel);
}

TEST(Units, UnknownUnitIsNamed) {
  try {
    parse_quantity("5.2 kNN");
    FAIL() << "no exception";
  } catch (const UnitError& e) {
    EXPECT_STREQ(e.what(), "unknown unit 'kNN'");
  }
}

TEST(Units, WrongDimensionSaysBoth) {
  try {
    parse_si("29 m", dim::angle);
    FAIL() << "no exception";
  } catch (const UnitError& e) {
    EXPECT_STREQ(e.what(), "unit is a length (m), expected an angle (rad)");
  }
}

TEST(Units, BekkerModulusWithTheWrongExponentIsRejected) {
  try {
    parse_si("1515 kN/m^3", dim::force_per_length_pow(2.9));
    FAIL() << "no exception";
  } catch (const UnitError& e) {
    EXPECT_STREQ(e.what(), "unit is N/m^3, expected N/m^2.9");
  }
}

TEST(Units, NotANumber) {
  EXPECT_THROW(parse_quantity("abc"), UnitError);
  EXPECT_THROW(parse_quantity(""), UnitError);
  EXPECT_THROW(parse_quantity("kN"), UnitError);
}

// The time step's range is written in microseconds and milliseconds (docs/scenarios.md).
TEST(Units, MicrosecondsAndMilliseconds) {
  EXPECT_NEAR(parse_si("10 us", dim::time), 1e-5, 1e-5 * kRel);
  EXPECT_NEAR(parse_si("10 ms", dim::time), 1e-2, 1e-2 * kRel);
}

// One rule, in to_si: a value must stay finite after conversion, whether parse_quantity or a
// value list applies the unit.
TEST(Units, OverflowAfterConversionIsAnError) {
  EXPECT_THROW(parse_si("1e308 MPa", dim::pressure), UnitError);
  EXPECT_THROW(to_si(1e308, 1e3), UnitError);
  EXPECT_DOUBLE_EQ(parse_si("1e300 MPa", dim::pressure), 1e306);
}

TEST(Units, EchoIsBounded) {
  EXPECT_EQ(echo("short"), "short");
  const std::string cut = echo(std::string(200, 'x'));
  EXPECT_EQ(cut, std::string(77, 'x') + "...");
  // Never inside a UTF-8 character: 76 ASCII bytes, then a two-byte character across byte 77.
  EXPECT_EQ(echo(std::string(76, 'a') + "\xc3\xa9" + std::string(100, 'b')), std::string(76, 'a') + "...");
}

TEST(Units, SiUnitsReadAsPeopleWriteThem) {
  EXPECT_EQ(si_unit(dim::pressure), "Pa");
  EXPECT_EQ(si_unit(dim::stress_per_length), "N/m^3");
  EXPECT_EQ(si_unit(dim::force_per_length_pow(1.9)), "N/m^1.9");
  EXPECT_EQ(si_unit(dim::per_force), "1/N");  // Krick's C_T
  EXPECT_EQ(si_unit(dim::inertia), "kg*m^2");
  EXPECT_EQ(si_unit(dim::angular_speed), "rad/s");
}
