#include "tyre/empirical.h"
#include "tyre/tyre_map.h"

#include <gtest/gtest.h>

#include "shear_part.h"
#include "tests/support/shipped.h"

#include <cmath>
#include <numbers>

using namespace offroad::tyre;
using offroad::test::shear_fx;
using offroad::test::table41_soil;
using offroad::test::table41_tyre;

namespace {
const double kDeg = std::numbers::pi / 180.0;
constexpr double kRel = 1e-14;  // the same formulas evaluated twice

// The shipped 7.50 x 18 tyre on the Table 4.1 loam, with the combination, the fit and the cone
// index under test (the loam's file gives no cone index).
EmpiricalModel make(EllipseCombination c = EllipseCombination::friction_ellipse, MobilityFit fit = MobilityFit::none,
                    double cone_index = 0.0) {
  EmpiricalParams p = EmpiricalModel::params_from(table41_tyre(), table41_soil());
  p.combination = c;
  p.mobility_fit = fit;
  p.cone_index_Pa = cone_index;
  return EmpiricalModel(p, table41_soil());
}

// The constants the model is given: the tyre file's.
const EmpiricalConstants& constants() { return table41_tyre().empirical; }
}  // namespace

TEST(Empirical, ReproducesEq22WithTheFrictionEllipseEq211) {
  const EmpiricalConstants& c = constants();  // LFC'max 0.55, B 5.14 /rad, COTmax 0.6, B_s 12.5
  const double w = 5200.0, s = 0.15, a = 12.0 * kDeg;
  const double cot = c.traction_coefficient_max * (1.0 - std::exp(-c.traction_shape_factor * s));
  const double lfc_max = c.lateral_force_coefficient_max * std::sqrt(1.0 - std::pow(cot / c.traction_coefficient_max, 2));
  const double lfc = lfc_max * (1.0 - std::exp(-c.lateral_shape_factor_per_rad * a));
  const TyreForces f = make().evaluate({s, a, w, 1.0});
  EXPECT_NEAR(shear_fx(f), cot * w, cot * w * kRel);
  EXPECT_NEAR(*f.fy_N, lfc * w, lfc * w * kRel);
  EXPECT_EQ(*f.fz_N, w);
  EXPECT_FALSE(f.mz_Nm.has_value());
}

TEST(Empirical, PureCorneringIsEq21) {
  const EmpiricalConstants& c = constants();
  const double a = 20.0 * kDeg;
  const double lfc = c.lateral_force_coefficient_max * (1.0 - std::exp(-c.lateral_shape_factor_per_rad * a));
  EXPECT_NEAR(*make().evaluate({0.0, a, 1000.0, 1.0}).fy_N, 1000.0 * lfc, 1000.0 * lfc * kRel);
}

TEST(Empirical, LockedWheelResultantIsEq212) {
  const EmpiricalConstants& c = constants();
  const double w = 5200.0;
  for (double a_deg : {0.0, 15.0, 60.0}) {
    const double a = a_deg * kDeg;
    const double lfc = c.lateral_force_coefficient_max, cot = c.traction_coefficient_max;
    const double r = w * cot * lfc / std::sqrt(lfc * lfc * std::cos(a) * std::cos(a) + cot * cot * std::sin(a) * std::sin(a));
    const TyreForces f = make().evaluate({-1.0, a, w, 1.0});
    EXPECT_NEAR(std::hypot(shear_fx(f), *f.fy_N), r, r * kRel);
    EXPECT_NEAR(shear_fx(f), -r * std::cos(a), r * 1e-12);  // opposite the sliding velocity
  }
  // The ends of the ellipse: COTmax W straight ahead.
  EXPECT_NEAR(shear_fx(make().evaluate({-1.0, 0.0, w, 1.0})), -c.traction_coefficient_max * w, 1e-9);
}

TEST(Empirical, KricksLinearLawEq210) {
  const EmpiricalConstants& c = constants();
  const double w = 5200.0, a = 3.0 * kDeg;
  const double c_alpha = c.lateral_shape_factor_per_rad * c.lateral_force_coefficient_max * w;
  const EmpiricalModel m = make(EllipseCombination::krick_linear);
  const TyreForces drive = m.evaluate({0.1, a, w, 1.0});
  const TyreForces brake = m.evaluate({-0.1, a, w, 1.0});
  EXPECT_NEAR(*drive.fy_N, (1.0 - c.krick_coefficient_per_N * shear_fx(drive)) * c_alpha * a, 1e-9);
  EXPECT_NEAR(*brake.fy_N, (1.0 - c.krick_coefficient_per_N * shear_fx(brake)) * c_alpha * a, 1e-9);
  // Lateral force falls with tractive force and rises with braking force (section 2.1.1).
  EXPECT_GT(*brake.fy_N, *drive.fy_N);
}

TEST(Empirical, FrictionEllipseFormIsSymmetricInTractionAndBraking) {
  // With one slip law for both, eq. 2.11 cannot tell traction from braking; that asymmetry
  // (section 7.4) is what the strip and spoke models add.
  const TyreForces drive = make().evaluate({0.2, 8.0 * kDeg, 5200.0, 1.0});
  const TyreForces brake = make().evaluate({-0.2, 8.0 * kDeg, 5200.0, 1.0});
  EXPECT_DOUBLE_EQ(*drive.fy_N, *brake.fy_N);
  EXPECT_DOUBLE_EQ(shear_fx(drive), -shear_fx(brake));
}

TEST(Empirical, MobilityNumberEq23AndFits) {
  // C = 500 kPa, b = 0.19 m, d = 0.84 m, W = 5.2 kN, delta/h = 0.04/0.19.
  const double emob = mobility_number(500e3, 0.19, 0.84, 5200.0, 0.04, 0.19);
  const double expected = 500e3 * 0.19 * 0.84 / 5200.0 * std::sqrt(0.04 / 0.19) / (1.0 + 0.19 / (2.0 * 0.84));
  EXPECT_NEAR(emob, expected, expected * kRel);

  const EmpiricalConstants& given = constants();
  const EmpiricalConstants gee = apply_mobility_fit(MobilityFit::gee_clough, 3.0, given);
  EXPECT_NEAR(gee.lateral_force_coefficient_max, 0.89 - 0.14 * 3.0, kRel);  // eq. 2.5
  EXPECT_NEAR(gee.lateral_shape_factor_per_rad * gee.lateral_force_coefficient_max, 2.18 + 0.38 * 3.0, 1e-12);  // eq. 2.6
  const EmpiricalConstants mc = apply_mobility_fit(MobilityFit::mcallister_crossply, 3.0, given);
  EXPECT_NEAR(mc.lateral_force_coefficient_max, 0.69 / 3.0 + 0.61, kRel);  // eq. 2.7
  EXPECT_NEAR(mc.lateral_shape_factor_per_rad * mc.lateral_force_coefficient_max, 2.34 + 0.088 * 3.0, 1e-12);  // eq. 2.8
  const EmpiricalConstants rad = apply_mobility_fit(MobilityFit::mcallister_radial, 3.0, given);
  EXPECT_EQ(rad.lateral_force_coefficient_max, given.lateral_force_coefficient_max);
  EXPECT_NEAR(rad.lateral_shape_factor_per_rad * rad.lateral_force_coefficient_max, 2.79 + 0.16 * 3.0, 1e-12);  // eq. 2.9
}

TEST(Empirical, MobilityFitIsAppliedAtTheOperatingLoad) {
  const EmpiricalModel m = make(EllipseCombination::friction_ellipse, MobilityFit::mcallister_crossply, 300e3);
  const double emob = mobility_number(300e3, 0.19, 0.84, 4000.0, 0.04, 0.19);
  EXPECT_NEAR(m.constants_at(4000.0).lateral_force_coefficient_max, 0.69 / emob + 0.61, kRel);
}

// The tyre map (tyre/tyre_map.h) at a non-finite operating point: non-finite forces and a failed
// status, for the vehicle's numerical checks to report, and no NaN converted to a grid index.
TEST(TyreMapGuard, ANonFiniteOperatingPointGivesNonFiniteForces) {
  const EmpiricalModel m = make();
  TyreMapGrid grid;
  grid.load_max_N = 20e3;
  const TyreMap map(m, grid);
  const double nan = std::nan("");
  for (const OperatingPoint& op : {OperatingPoint{nan, 0.1, 5.2e3, 1.0}, OperatingPoint{0.1, nan, 5.2e3, 1.0},
                                   OperatingPoint{0.1, 0.1, nan, 1.0}}) {
    const TyreForces f = map.evaluate(op);
    EXPECT_TRUE(std::isnan(*f.fx_N) && std::isnan(*f.fy_N));
    EXPECT_NE(f.status, SolveStatus::ok);
  }
  EXPECT_TRUE(std::isfinite(*map.evaluate({0.1, 0.1, 5.2e3, 1.0}).fx_N));
}

