#include "tyre/soil.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/shipped.h"

using namespace offroad::tyre;
using offroad::test::shipped_soil;
using offroad::test::table41_soil;

namespace {
constexpr double kRel = 1e-12;  // closed forms evaluated two ways: rounding only
const double kDeg = std::numbers::pi / 180.0;
}

TEST(Soil, BekkerPressureOfTable41) {
  const Soil& s = table41_soil();  // K_c = 1.72 kN/m^1.9, K_phi = 1515 kN/m^2.9, n = 0.9
  const double b = 0.204, z = 0.03;
  const double expected = (1.72e3 / b + 1515e3) * std::pow(z, 0.9);
  EXPECT_NEAR(bekker_pressure(s, b, z), expected, expected * kRel);
  EXPECT_EQ(bekker_pressure(s, b, 0.0), 0.0);
  EXPECT_NEAR(bekker_sinkage(s, b, expected), z, z * 1e-12);
}

TEST(Soil, JanosiShearAndMohrCoulombStrength) {
  const Soil& s = table41_soil();  // c = 4 kPa, phi = 29 deg, K = 0.029 m
  const double sigma = 70e3, j = 0.02;
  const double tau_max = 4e3 + sigma * std::tan(29.0 * kDeg);
  EXPECT_NEAR(shear_strength(s, sigma), tau_max, tau_max * kRel);
  EXPECT_NEAR(janosi_shear_stress(s, sigma, j), tau_max * (1.0 - std::exp(-j / 0.029)), tau_max * kRel);
  EXPECT_EQ(janosi_shear_stress(s, sigma, 0.0), 0.0);
  // j = K mobilises 1 - 1/e of the strength.
  EXPECT_NEAR(shear_mobilisation(s, 0.029), 1.0 - std::exp(-1.0), kRel);
}

TEST(Soil, ThrustOfARectangularPatchMatchesItsClosedForm) {
  // facts.md: F = (A c + W tan phi)[1 - K/(i l)(1 - exp(-i l/K))] under uniform pressure, j = i x.
  const Soil& s = table41_soil();  // c = 4 kPa, phi = 29 deg, K = 0.029 m
  const double b = 0.204, l = 0.36, w = 5200.0, i = 0.2;
  const double sigma = w / (b * l);
  const int n = 20000;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = (k + 0.5) * l / n;
    sum += janosi_shear_stress(s, sigma, i * x) * b * l / n;
  }
  const double closed = (b * l * 4e3 + w * std::tan(29.0 * kDeg)) *
                        (1.0 - 0.029 / (i * l) * (1.0 - std::exp(-i * l / 0.029)));
  EXPECT_NEAR(sum, closed, closed * 1e-7);  // midpoint rule with 20000 strips: error ~ 1e-9 relative
}

TEST(Soil, RubberFrictionEq217) {
  // The loam with an adhesion and a rubber friction angle of its own (the loader makes them the
  // cohesion and phi unless the file says otherwise): eq. 2.17 must read these two, not c and phi.
  Soil s = table41_soil();
  s.adhesion_Pa = 1.5e3;
  s.rubber_friction_angle_rad = 20.0 * kDeg;
  EXPECT_NEAR(rubber_friction_stress(s, 50e3), 1.5e3 + 50e3 * std::tan(20.0 * kDeg), kRel * 2e4);
}

TEST(Soil, HardSurfaceIsCoulombFriction) {
  const Soil& s = shipped_soil("concrete-dry");  // mu = 0.8
  ASSERT_TRUE(s.is_hard);
  EXPECT_DOUBLE_EQ(shear_strength(s, 1e5), 0.8e5);
  EXPECT_DOUBLE_EQ(rubber_friction_stress(s, 1e5), 0.8e5);
  EXPECT_EQ(bekker_sinkage(s, 0.2, 1e5), 0.0);
}

TEST(Soil, RankinePassiveResistance) {
  const Soil& s = table41_soil();  // c = 4 kPa, phi = delta_f = 29 deg, gamma = 15 kN/m^3, q = 0
  const double kp = std::pow(std::tan(std::numbers::pi / 4.0 + 29.0 * kDeg / 2.0), 2);
  const double z = 0.05;
  const double expected = (15e3 * z * z * kp / 2.0 + 4e3 * z * 2.0 * std::sqrt(kp)) * std::cos(29.0 * kDeg);
  EXPECT_NEAR(passive_resistance_per_length(s, z), expected, expected * kRel);
  // Rankine's K_p for phi = 30 deg is exactly 3.
  EXPECT_NEAR(rankine_passive_coefficients(30.0 * kDeg).n_q, 3.0, 1e-12);
}
