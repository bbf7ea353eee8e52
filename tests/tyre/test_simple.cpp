// Tests of the chapter 3 simple model (tyre/simple.h): claims of sections 3.2 and 3.3.
#include "tyre/simple.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/field_probes.h"
#include "tests/support/shipped.h"
#include "tyre/soil_fields.h"
#include "tyre/tyre_spec_fields.h"

namespace offroad::tyre {
namespace {

using test::table41_soil;

// The shipped 7.50 x 18 tyre, on the Table 4.1 loam unless a test is about the soil.
SimpleModel model(const Soil& soil = table41_soil(), double radial_stiffness = 0.0) {
  SimpleParams p = SimpleModel::params_from(test::table41_tyre(), soil);
  if (radial_stiffness > 0.0) p.radial_stiffness_N_per_m = radial_stiffness;
  return SimpleModel(p, soil);
}

OperatingPoint rolling(double slip = 0.0, double load = 5.2e3) {
  OperatingPoint op;
  op.slip = slip;
  op.load_N = load;
  return op;
}

double max_of(const std::vector<SpokeSample>& p, double SpokeSample::*field) {
  double m = 0.0;
  for (const SpokeSample& s : p) m = std::max(m, s.*field);
  return m;
}

// The wheel centre's position in the profile's frame: x_m is measured from the middle of the
// contact line; the tip of a spoke is (R - DR) sin(theta) + eta_x cos(theta) ahead of the wheel centre.
double wheel_centre_x(const std::vector<SpokeSample>& p, double radius) {
  const SpokeSample& s = p.front();
  return s.x_m - ((radius - s.radial_deflection_m) * std::sin(s.theta_rad) + s.eta_x_m * std::cos(s.theta_rad));
}

// Section 3.2 (Fig. 3.6-3.8): the static tyre's sinkage and deflection peak at the centre, symmetric;
// the vertical sum equals the load (eq. 3.14 / 3.15, subroutine "Angle").
TEST(SimpleStatic, SymmetricWithMaximumAtCentre) {
  std::vector<SpokeSample> p;
  const TyreForces f = model().evaluate_static_profile(5.2e3, p);
  ASSERT_EQ(f.status, SolveStatus::ok);
  EXPECT_NEAR(*f.fz_N, 5.2e3, 1e-4 * 5.2e3);
  const size_t n = p.size();
  ASSERT_GE(n, 10u);
  for (size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(p[i].sinkage_m, p[n - 1 - i].sinkage_m, 1e-9 * *f.sinkage_m);
    EXPECT_NEAR(p[i].fz_N, p[n - 1 - i].fz_N, 1e-9 * 5.2e3);
    EXPECT_NEAR(p[i].fx_N, -p[n - 1 - i].fx_N, 1e-9 * 5.2e3);
  }
  for (size_t i = 0; i + 1 < n / 2; ++i) {
    EXPECT_LT(p[i].sinkage_m, p[i + 1].sinkage_m);
    EXPECT_LT(p[i].radial_deflection_m, p[i + 1].radial_deflection_m);
  }
  EXPECT_NEAR(*f.fx_N, 0.0, 1e-6 * 5.2e3);
  EXPECT_FALSE(f.fy_N.has_value());
  EXPECT_FALSE(f.mz_Nm.has_value());
}

// Section 3.3.1 (Fig. 3.13 / 3.14): the centre of pressure of the rolling tyre is ahead of the
// wheel centre, and in the compacted rear region the sinkage stays at its maximum.
TEST(SimpleRolling, CentreOfPressureAheadAndSinkageHeldInCompactedRegion) {
  for (double slip : {0.0, 0.1, 0.3}) {
    std::vector<SpokeSample> p;
    const TyreForces f = model().evaluate_profile(rolling(slip), p);
    ASSERT_EQ(f.status, SolveStatus::ok);
    EXPECT_NEAR(*f.fz_N, 5.2e3, 1e-4 * 5.2e3);
    double moment = 0.0, sum = 0.0;
    for (const SpokeSample& s : p) {
      moment += s.fz_N * s.x_m;
      sum += s.fz_N;
    }
    const double cop_ahead_of_wheel_centre = moment / sum - wheel_centre_x(p, 0.42);
    EXPECT_GT(cop_ahead_of_wheel_centre, 0.01) << "slip " << slip;  // at least 1 cm ahead
    size_t peak = 0;
    for (size_t i = 0; i < p.size(); ++i)
      if (p[i].sinkage_m > p[peak].sinkage_m) peak = i;
    EXPECT_GE(p.size() - peak, 10u);  // a compacted region of 10 spokes or more
    for (size_t i = peak; i < p.size(); ++i) EXPECT_DOUBLE_EQ(p[i].sinkage_m, *f.sinkage_m);
    EXPECT_GT(*f.rolling_resistance_N, 0.0);
  }
}

// Section 3.3.2 (Fig. 3.15 / 3.16): stiffer radial spokes give less deflection, more sinkage and a
// shorter contact.
TEST(SimpleRolling, StifferTyreLessDeflectionMoreSinkageShorterContact) {
  double last_dr = 1e300, last_z = 0.0, last_l = 1e300;
  for (double kr : {2.0e3, 4.15e3, 8.0e3, 16.0e3}) {
    std::vector<SpokeSample> p;
    const TyreForces f = model(table41_soil(), kr).evaluate_profile(rolling(), p);
    ASSERT_EQ(f.status, SolveStatus::ok);
    const double dr = max_of(p, &SpokeSample::radial_deflection_m);
    EXPECT_LT(dr, last_dr) << "K_r " << kr;
    EXPECT_GT(*f.sinkage_m, last_z) << "K_r " << kr;
    EXPECT_LT(*f.contact_length_m, last_l) << "K_r " << kr;
    last_dr = dr;
    last_z = *f.sinkage_m;
    last_l = *f.contact_length_m;
  }
}

// Section 3.3.3 (Fig. 3.17 / 3.18): a stronger soil (larger moduli) gives less sinkage, a shorter
// contact and a higher ground pressure.
TEST(SimpleRolling, StrongerSoilLessSinkageShorterContactHigherPressure) {
  double last_z = 1e300, last_l = 1e300, last_p = 0.0;
  for (double k : {0.5, 1.0, 2.0, 4.0}) {
    Soil soil = table41_soil();  // the loam with its two Bekker moduli scaled, the seed's sweep
    soil.cohesive_modulus *= k;
    soil.frictional_modulus *= k;
    std::vector<SpokeSample> p;
    const TyreForces f = model(soil).evaluate_profile(rolling(), p);
    ASSERT_EQ(f.status, SolveStatus::ok);
    double pressure = 0.0;  // peak ground pressure f_g / CAH
    for (const SpokeSample& s : p)
      pressure = std::max(pressure, s.fg_N / (0.204 * 0.42 * (M_PI / 180.0) * std::cos(s.theta_rad)));
    EXPECT_LT(*f.sinkage_m, last_z) << "moduli x" << k;
    EXPECT_LT(*f.contact_length_m, last_l) << "moduli x" << k;
    EXPECT_GT(pressure, last_p) << "moduli x" << k;
    last_z = *f.sinkage_m;
    last_l = *f.contact_length_m;
    last_p = pressure;
  }
}

// Fx rises with slip (traction) and is negative when braking; the model is planar.
TEST(SimpleRolling, LongitudinalForceRisesWithSlipPlanar) {
  const SimpleModel m = model();
  double last = -1e300;
  for (double s : {-0.9, -0.5, -0.1, 0.0, 0.1, 0.3, 0.6, 0.95}) {
    const TyreForces f = m.evaluate(rolling(s));
    ASSERT_EQ(f.status, SolveStatus::ok);
    EXPECT_GT(*f.fx_N, last) << "slip " << s;
    EXPECT_FALSE(f.fy_N.has_value());
    last = *f.fx_N;
  }
}

// On a hard surface the simple model runs the Sharp and El-Nashar spoke model: no sinkage, and
// the resultant force never exceeds mu times the load.
TEST(SimpleHard, HardSurfaceNoSinkageFrictionBound) {
  const SimpleModel m = model(test::shipped_soil("concrete-dry"));
  for (double s : {-1.0, -0.3, 0.0, 0.2, 0.95}) {
    const TyreForces f = m.evaluate(rolling(s));
    ASSERT_EQ(f.status, SolveStatus::ok);
    EXPECT_EQ(*f.sinkage_m, 0.0);
    EXPECT_LE(std::abs(*f.fx_N), 0.8 * 5.2e3 * (1.0 + 1e-6));
  }
}

// The contact centre (the middle of the contact line, docs interpretation 6) lies ahead of the
// point below the wheel centre on soft soil, by contact_offset_m; the wheel centre is therefore at
// -contact_offset_m in the profile's frame, whichever sample it is recovered from. On a hard
// surface the static tyre is symmetric and the offset is 0.
TEST(SimpleContactOffset, RecoveredFromEverySampleAndZeroForStaticTyreOnHardSurface) {
  for (double slip : {-0.5, 0.0, 0.3}) {
    std::vector<SpokeSample> p;
    const TyreForces f = model().evaluate_profile(rolling(slip), p);
    ASSERT_EQ(f.status, SolveStatus::ok);
    ASSERT_TRUE(f.contact_offset_m.has_value());
    for (size_t i = 0; i < p.size(); ++i) {
      std::vector<SpokeSample> one(p.begin() + i, p.begin() + i + 1);
      // Both sides are sums of terms of 0.1-0.2 m: equal to rounding, 1e-12 m.
      EXPECT_NEAR(-wheel_centre_x(one, 0.42), *f.contact_offset_m, 1e-12) << "slip " << slip << " spoke " << i;
    }
    EXPECT_GT(*f.contact_offset_m, 0.02) << "slip " << slip;  // the soft patch reaches forward
  }
  std::vector<SpokeSample> p;
  const TyreForces f = model(test::shipped_soil("concrete-dry")).evaluate_static_profile(5.2e3, p);
  ASSERT_EQ(f.status, SolveStatus::ok);
  EXPECT_NEAR(*f.contact_offset_m, 0.0, 1e-15);  // mirror spokes: 0 to the rounding of the tips
}

// The simple model refuses what the tyre and soil files' rules refuse, at the same bounds
// (tyre/tyre_spec_fields.h): the radius, the contact width and the spoke spacing it takes from the
// tyre file, and a hard surface's friction coefficient.
TEST(SimpleParams, RefusesWhatTheFilesRefuseAtTheSameBounds) {
  const Soil& loam = test::shipped_soil("sandy-loam-table-4.1");
  const int probes = test::expect_refused_outside_bounds(
      kTyreSpecFields, test::shipped_tyre("7.50x18-table-4.1"),
      [](const Field<TyreSpec>& f) { return f.is("unloaded_radius") || f.is("contact_width") || f.is("spoke.spacing"); },
      "simple model", [&](const TyreSpec& spec) { SimpleModel(SimpleModel::params_from(spec, loam), loam); });
  EXPECT_EQ(probes, 2 + 2 + 4);
  SimpleParams p;
  p.radius_m = 0.0;
  try {
    SimpleModel m(p, loam);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "simple model: unloaded_radius (R) = 0: must be > 0");
  }
  for (const test::BoundProbe& b : test::bound_probes(soil_field("friction_coefficient").range)) {
    const Soil hard = test::hard_soil(b.value);
    if (b.allowed) {
      EXPECT_NO_THROW(SimpleModel(SimpleParams{}, hard)) << b.value;
    } else {
      EXPECT_THROW(SimpleModel(SimpleParams{}, hard), std::invalid_argument) << b.value;
    }
  }
}

}  // namespace
}  // namespace offroad::tyre
