// Tests of the chapter 5 multi-spoke model on deformable soil (tyre/spoke.h). Each test is a claim
// of the seed (section cited) or a property of the formulation; tolerances say why they are so.
#include "tyre/root_find.h"
#include "tyre/spoke.h"
#include "tyre/spoke_hard.h"
#include "tyre/tyre_map.h"

#include "tests/support/field_probes.h"
#include "tests/support/shipped.h"
#include "tyre/soil_fields.h"
#include "tyre/tyre_spec_fields.h"
#include "tests/support/towed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace offroad::tyre {
namespace {

constexpr double kDeg = M_PI / 180.0;

using test::table41_soil;
using test::table41_tyre;

// The shipped 7.50 x 18 tyre, on the Table 4.1 loam unless a test is about the soil.
SpokeModel model(const Soil& soil = table41_soil()) {
  return SpokeModel(SpokeModel::params_from(table41_tyre(), soil), soil);
}

OperatingPoint point(double slip, double alpha_deg, double load_N = 5.2e3) {
  OperatingPoint op;
  op.slip = slip;
  op.slip_angle_rad = alpha_deg * kDeg;
  op.load_N = load_N;
  return op;
}

// Fig. 7.1: the static tyre's sinkage and radial deflection peak at the centre and fall
// symmetrically to the ends; both grow with load.
TEST(SpokeStatic, SinkageAndDeflectionLargestAtCentreAndSymmetric) {
  const SpokeModel m = model();
  double last_z = 0.0, last_dr = 0.0;
  for (double load : {2.0e3, 6.0e3, 12.0e3}) {
    std::vector<SpokeSample> p;
    const TyreForces f = m.evaluate_static_profile(load, p);
    ASSERT_EQ(f.status, SolveStatus::ok);
    ASSERT_GE(p.size(), 6u);
    const size_t n = p.size();
    for (size_t i = 0; i < n; ++i) {
      // Mirror spokes agree to 1e-9 of the peak: the two halves are solved independently.
      EXPECT_NEAR(p[i].sinkage_m, p[n - 1 - i].sinkage_m, 1e-9 * p[n / 2].sinkage_m);
      EXPECT_NEAR(p[i].radial_deflection_m, p[n - 1 - i].radial_deflection_m, 1e-9 * p[n / 2].radial_deflection_m);
      EXPECT_NEAR(p[i].x_m, -p[n - 1 - i].x_m, 1e-9);
    }
    for (size_t i = 0; i + 1 < n / 2; ++i) {  // rising from the front edge to the centre
      EXPECT_LT(p[i].sinkage_m, p[i + 1].sinkage_m);
      EXPECT_LT(p[i].radial_deflection_m, p[i + 1].radial_deflection_m);
    }
    EXPECT_NEAR(*f.fx_N, 0.0, 1e-6 * load);
    EXPECT_GT(p[n / 2].sinkage_m, last_z);
    EXPECT_GT(p[n / 2].radial_deflection_m, last_dr);
    last_z = p[n / 2].sinkage_m;
    last_dr = p[n / 2].radial_deflection_m;
  }
}

// Section 3.3.1 / 5.3: behind the deepest point the soil does not recover, so sinkage stays at Z_max.
TEST(SpokeRolling, SinkageStaysAtMaximumInCompactedRegion) {
  std::vector<SpokeSample> p;
  const TyreForces f = model().evaluate_profile(point(0.1, 10.0), p);
  ASSERT_EQ(f.status, SolveStatus::ok);
  size_t peak = 0;
  for (size_t i = 0; i < p.size(); ++i)
    if (p[i].sinkage_m > p[peak].sinkage_m) peak = i;
  ASSERT_LT(peak + 1, p.size());
  for (size_t i = peak; i < p.size(); ++i) EXPECT_DOUBLE_EQ(p[i].sinkage_m, *f.sinkage_m);
}

// Section 7.3, Fig. 7.5 / 7.7: on soft soil Fy rises with slip angle in a saturating way, with no
// peak up to 30 deg. At large wheel slip the shear displacement points mostly backwards and turns
// towards the side only slowly with alpha (tan beta = (1 - s) tan(alpha) / s, eq. 5.35-5.36), so
// Fy saturates later: at s = 0.3 the range is 0-45 deg, where beta reaches 67 deg (at s = 0.1 and
// 30 deg it is 79 deg).
TEST(SpokeRolling, LateralForceSaturatesWithSlipAngleWithoutPeakTo30Deg) {
  const SpokeModel m = model();
  for (double slip : {0.05, 0.1, 0.3}) {
    std::vector<double> fy;
    const double alpha_max = slip < 0.2 ? 30.0 : 45.0;
    for (double a = 0.0; a <= alpha_max + 1e-9; a += 2.5) fy.push_back(*m.evaluate(point(slip, a)).fy_N);
    for (size_t i = 1; i < fy.size(); ++i) EXPECT_GT(fy[i], fy[i - 1]) << "slip " << slip << " step " << i;
    // Saturating: each 2.5 deg step adds less than the one before it (concave), and the last 5 deg
    // add less than half of what the first 5 deg add.
    for (size_t i = 2; i < fy.size(); ++i)
      EXPECT_LT(fy[i] - fy[i - 1], fy[i - 1] - fy[i - 2]) << "slip " << slip << " step " << i;
    EXPECT_LT(fy.back() - fy[fy.size() - 3], (fy[2] - fy[0]) / 2.0) << "slip " << slip;
  }
}

// Section 7.4, Fig. 7.11: at a given slip angle the lateral force falls as wheel slip grows.
TEST(SpokeRolling, LateralForceFallsAsSlipGrows) {
  const SpokeModel m = model();
  for (double a : {5.0, 10.0, 20.0}) {
    double last = 1e300;
    for (double s : {0.1, 0.2, 0.3, 0.5, 0.8}) {
      const double fy = *m.evaluate(point(s, a)).fy_N;
      EXPECT_LT(fy, last) << "alpha " << a << " slip " << s;
      last = fy;
    }
  }
}

// Section 7.3, Fig. 7.6: increasing slip angle reduces the longitudinal force.
TEST(SpokeRolling, LongitudinalForceFallsAsSlipAngleGrows) {
  const SpokeModel m = model();
  for (double s : {0.1, 0.3, 0.6}) {
    double last = 1e300;
    for (double a = 0.0; a <= 30.0 + 1e-9; a += 5.0) {
      const double fx = *m.evaluate(point(s, a)).fx_N;
      EXPECT_LT(fx, last) << "slip " << s << " alpha " << a;
      last = fx;
    }
  }
}

// Section 7.2, Fig. 7.3 / 7.4: Fy and Fx grow with load, Fx about linearly over +-20 % of 5.2 kN.
// Fx is the net force (thrust less rolling resistance); at slips of 10 % and below the rolling
// resistance grows faster with load than the thrust (see the docs), so the claim is tested from 20 %.
TEST(SpokeRolling, ForcesGrowWithLoadFxAboutLinearly) {
  const SpokeModel m = model();
  for (double a : {5.0, 10.0, 30.0}) {
    double last = 0.0;
    for (double w : {2e3, 4e3, 6e3, 8e3, 12e3}) {
      const double fy = *m.evaluate(point(0.1, a, w)).fy_N;
      EXPECT_GT(fy, last) << "alpha " << a << " load " << w;
      last = fy;
    }
  }
  for (double s : {0.2, 0.3, 0.5}) {
    const double lo = *m.evaluate(point(s, 0.0, 0.8 * 5.2e3)).fx_N;
    const double mid = *m.evaluate(point(s, 0.0, 5.2e3)).fx_N;
    const double hi = *m.evaluate(point(s, 0.0, 1.2 * 5.2e3)).fx_N;
    EXPECT_LT(lo, mid);
    EXPECT_LT(mid, hi);
    // "Approximately linear": the midpoint lies within 3 % of |Fx| of the chord through the ends.
    EXPECT_NEAR(mid, 0.5 * (lo + hi), 0.03 * std::abs(mid)) << "slip " << s;
  }
}

// Section 7.3, Fig. 7.9: |Mz| rises with slip angle, peaks and falls; aligning (negative for
// alpha > 0, about the centre of the contact line); its initial slope grows with load.
TEST(SpokeRolling, AligningMomentRisesPeaksFallsAndSlopeGrowsWithLoad) {
  const SpokeModel m = model();
  double last_slope = 0.0;
  for (double w : {3e3, 5.2e3, 8e3}) {
    std::vector<double> mz;
    for (double a = 0.0; a <= 45.0 + 1e-9; a += 2.5) mz.push_back(*m.evaluate(point(0.1, a, w)).mz_Nm);
    size_t peak = 0;
    for (size_t i = 0; i < mz.size(); ++i) {
      if (i > 0) {
        EXPECT_LT(mz[i], 0.0) << "load " << w;
      }
      if (std::abs(mz[i]) > std::abs(mz[peak])) peak = i;
    }
    EXPECT_GT(peak, 1u) << "load " << w;
    EXPECT_LT(peak + 1, mz.size()) << "load " << w;
    EXPECT_LT(std::abs(mz.back()), 0.98 * std::abs(mz[peak])) << "load " << w;  // falls after the peak
    const double slope = std::abs(mz[1]) / 2.5;
    EXPECT_GT(slope, last_slope) << "load " << w;
    last_slope = slope;
  }
}

// Section 7.4, Fig. 7.15 (friction ellipse): at the same slip angle and the same magnitude of
// longitudinal force, braking leaves more lateral force than traction. Slip is measured from the
// unloaded radius, so the slip s0 at which Fx = 0 is positive (about 0.09); at equal distance
// |s - s0| from it braking also gives more. (At equal |s| it does not: see the docs.)
TEST(SpokeRolling, BrakingGivesMoreLateralForceThanTraction) {
  const SpokeModel m = model();
  for (double a : {5.0, 10.0, 20.0}) {
    // Slip at which Fx reaches a target, by bisection on the monotone Fx(s).
    auto slip_for = [&](double fx_target, double lo, double hi) {
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (*m.evaluate(point(mid, a)).fx_N < fx_target) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
      return 0.5 * (lo + hi);
    };
    const double s0 = slip_for(0.0, -0.5, 0.5);
    EXPECT_GT(s0, 0.0);
    for (double fx : {500.0, 1000.0, 1500.0}) {
      const double fy_traction = *m.evaluate(point(slip_for(fx, s0, 0.99), a)).fy_N;
      const double fy_braking = *m.evaluate(point(slip_for(-fx, -0.99, s0), a)).fy_N;
      EXPECT_GT(fy_braking, fy_traction) << "alpha " << a << " |Fx| " << fx;
    }
    for (double d : {0.1, 0.2, 0.3}) {
      EXPECT_GT(*m.evaluate(point(s0 - d, a)).fy_N, *m.evaluate(point(s0 + d, a)).fy_N) << "alpha " << a;
    }
  }
}

// Zero slip angle gives zero lateral force and moment; Fy and Mz are odd in alpha, Fx even.
TEST(SpokeRolling, LateralForceZeroAtZeroAngleAndOddInAlpha) {
  const SpokeModel m = model();
  const TyreForces zero = m.evaluate(point(0.0, 0.0));
  EXPECT_EQ(*zero.fy_N, 0.0);
  EXPECT_EQ(*zero.mz_Nm, 0.0);
  for (double s : {-0.5, 0.0, 0.2}) {
    for (double a : {3.0, 15.0, 40.0}) {
      const TyreForces p = m.evaluate(point(s, a)), n = m.evaluate(point(s, -a));
      // Mirror images are solved by the same arithmetic with the sign of dy flipped: 1e-9 relative.
      EXPECT_NEAR(p.fy_N.value(), -n.fy_N.value(), 1e-9 * std::abs(*p.fy_N));
      EXPECT_NEAR(p.mz_Nm.value(), -n.mz_Nm.value(), 1e-9 * std::abs(*p.mz_Nm) + 1e-9);
      EXPECT_NEAR(p.fx_N.value(), n.fx_N.value(), 1e-9 * std::abs(*p.fx_N) + 1e-9);
      EXPECT_GT(*p.fy_N, 0.0);
    }
  }
}

// Section 5.6, remark 2: with the soil made infinitely stiff the model becomes the hard-surface
// spoke model. Moduli x 1e6, c = 0, tan(phi) = mu, K -> 0 gives a Coulomb contact of friction mu;
// raising the strength as well (c huge) gives tips that never slide (hard model with mu large).
TEST(SpokeHardLimit, StiffSoilApproachesHardSurfaceModelWithin2Percent) {
  const double mu = 0.8;
  // The limits are synthetic soils: the Table 4.1 loam with only the properties the remark is
  // about changed (no shipped soil is a rigid Coulomb surface on the soil side of the model).
  Soil stiff = table41_soil();
  stiff.cohesive_modulus *= 1e6;
  stiff.frictional_modulus *= 1e6;
  stiff.cohesion_Pa = 0.0;
  stiff.friction_angle_rad = std::atan(mu);
  stiff.shear_deformation_modulus_m = 1e-6;
  Soil strong = stiff;
  strong.cohesion_Pa = 1e12;
  strong.shear_deformation_modulus_m = 1e-5;
  const struct {
    Soil soil;
    double mu;
  } cases[] = {{stiff, mu}, {strong, 1e6}};
  // At 1 deg spacing: with tips that never slide, a spoke entering the patch brings its stuck
  // tip force at once, and at the shipped 1.5 deg that step in F_z (about 1 % of the load when
  // braking at s = -0.3) is more than the load tolerance; the limit itself is the claim here.
  TyreSpec spec = table41_tyre();
  spec.spoke.spacing_rad = 1.0 * kDeg;
  for (const auto& c : cases) {
    const SpokeModel soft(SpokeModel::params_from(spec, c.soil), c.soil);
    for (double s : {-0.3, 0.05, 0.2}) {
      for (double a : {2.0, 10.0}) {
        // The hard-surface model of the same spokes, as SpokeModel calls it on a hard soil, called
        // directly: mu = 1e6 (tips that never slide) is beyond the soil files' (0, 3], which a
        // SpokeModel checks its soil against.
        const TyreForces fs = soft.evaluate(point(s, a));
        const TyreForces fh = hard_surface_spoke_forces(soft.tyre(), c.mu, point(s, a), nullptr, nullptr);
        ASSERT_EQ(fs.status, SolveStatus::ok);
        ASSERT_EQ(fh.status, SolveStatus::ok);
        const double scale = std::max(std::abs(*fh.fx_N), std::abs(*fh.fy_N));
        EXPECT_NEAR(*fs.fx_N, *fh.fx_N, 0.02 * scale) << "s " << s << " a " << a << " mu " << c.mu;
        EXPECT_NEAR(*fs.fy_N, *fh.fy_N, 0.02 * scale) << "s " << s << " a " << a << " mu " << c.mu;
        EXPECT_NEAR(*fs.contact_length_m, *fh.contact_length_m, 0.02 * *fh.contact_length_m);
      }
    }
  }
}

// Every operating point of the grid on five surfaces: finite forces, vertical sum within 0.5 % of
// the load, status ok. Snow (n = 1.6, k_phi = 197 kN/m^3.6) cannot carry more than about 2.3 kN
// before the wheel has sunk to 80 deg of entry angle, nearly to its hub: there the model must
// report no_bracket rather than fail silently (see the docs).
TEST(SpokeGrid, FiniteForcesLoadMetStatusOkOnFiveSurfaces) {
  struct Case {
    Soil soil;
    double max_load_N;
  };
  const Case cases[] = {{table41_soil(), 15e3},
                        {test::shipped_soil("dry-sand-lll"), 15e3},
                        {test::shipped_soil("heavy-clay-25-wes"), 15e3},
                        {test::shipped_soil("snow-us"), 2e3},
                        {test::shipped_soil("concrete-dry"), 15e3}};
  for (const Case& c : cases) {
    const SpokeModel m = model(c.soil);
    for (double s : {-0.9, -0.5, -0.1, 0.0, 0.1, 0.5, 0.95}) {
      for (double a : {0.0, 10.0, 30.0, 45.0}) {
        for (double w : {1e3, 2e3, 5.2e3, 10e3, 15e3}) {
          if (w > c.max_load_N) continue;
          const TyreForces f = m.evaluate(point(s, a, w));
          SCOPED_TRACE(c.soil.name + " s " + std::to_string(s) + " a " + std::to_string(a) + " W " + std::to_string(w));
          EXPECT_EQ(f.status, SolveStatus::ok);
          EXPECT_NEAR(*f.fz_N, w, 0.005 * w);
          EXPECT_TRUE(std::isfinite(*f.fx_N) && std::isfinite(*f.fy_N) && std::isfinite(*f.mz_Nm));
          EXPECT_TRUE(std::isfinite(*f.sinkage_m) && std::isfinite(*f.contact_length_m));
        }
      }
    }
  }
  const SpokeModel m = model(test::shipped_soil("snow-us"));
  for (double w : {3e3, 15e3}) {
    const TyreForces f = m.evaluate(point(0.1, 10.0, w));
    EXPECT_EQ(f.status, SolveStatus::no_bracket);
    EXPECT_TRUE(std::isfinite(*f.fx_N) && std::isfinite(*f.fy_N));
  }
}

// A warm start from a neighbouring point's solution gives the cold answer: both stop on the same
// load tolerance (1e-5 W), so forces agree to a few 1e-5 of the load.
TEST(SpokeWarmStart, SameAnswerAsCold) {
  const SpokeModel m = model();
  WarmStart warm;
  m.evaluate(point(0.12, 11.0, 5.0e3), &warm);
  for (double s : {0.1, 0.11, -0.2, 0.6}) {
    const OperatingPoint op = point(s, 10.0, 5.2e3);
    const TyreForces cold = m.evaluate(op);
    const TyreForces hot = m.evaluate(op, &warm);
    ASSERT_EQ(hot.status, SolveStatus::ok);
    EXPECT_NEAR(*hot.fx_N, *cold.fx_N, 5e-4 * op.load_N);
    EXPECT_NEAR(*hot.fy_N, *cold.fy_N, 5e-4 * op.load_N);
    EXPECT_NEAR(*hot.mz_Nm, *cold.mz_Nm, 5e-4 * op.load_N * 0.1);
    EXPECT_NEAR(warm.entry_angle_rad, 0.0, 1.0);  // updated to a sane value
  }
}

// Tabulated (tyre/tyre_map.h, as the vehicle uses it): within 1 % of the peak force of the direct
// model anywhere in the range a wheel sees.
TEST(SpokeTable, TabulatedWithinOnePercentOfPeakForce) {
  const SpokeParams p = SpokeModel::params_from(table41_tyre(), table41_soil());
  const SpokeModel direct(p, table41_soil());
  TyreMapGrid grid;
  grid.load_max_N = 16.0e3;  // 3 x the Table 4.1 load
  const TyreMap table(direct, grid);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> us(-1.0, 1.0), ua(-60.0, 60.0), uw(0.5e3, 16.0e3);
  double worst_fx = 0.0, worst_fy = 0.0;
  for (int i = 0; i < 300; ++i) {
    const OperatingPoint op = point(us(rng), ua(rng), uw(rng));
    const TyreForces d = direct.evaluate(op), t = table.evaluate(op);
    // Peak forces at this load: the largest |Fx| (locked, s = -1) and |Fy| (s = 0, 60 deg).
    const double peak_fx = std::abs(*direct.evaluate(point(-1.0, 0.0, op.load_N)).fx_N);
    const double peak_fy = std::abs(*direct.evaluate(point(0.0, 60.0, op.load_N)).fy_N);
    worst_fx = std::max(worst_fx, std::abs(*t.fx_N - *d.fx_N) / peak_fx);
    worst_fy = std::max(worst_fy, std::abs(*t.fy_N - *d.fy_N) / peak_fy);
  }
  EXPECT_LE(worst_fx, 0.01);
  EXPECT_LE(worst_fy, 0.01);
  RecordProperty("worst_fx_fraction_of_peak", std::to_string(worst_fx));
  RecordProperty("worst_fy_fraction_of_peak", std::to_string(worst_fy));
}

// Interpretation 6 (docs): Mz and SpokeSample::x_m refer to the contact centre, the middle of the
// contact line, and contact_offset_m says how far that lies ahead of the point below the wheel
// centre. A tip is (R - DR) sin(theta) + eta_x cos(theta) ahead of the wheel centre and x_m ahead of
// the contact centre, so their difference is the offset, for every sample. The moment about the
// point below the hub, which a vehicle applying the forces there needs, is then Mz + Fy x_c. On
// Table 4.1 soil the patch reaches further forward than back: the undeformed tread enters the
// surface where the circle of radius R about the hub meets it, at height h = R - DR_0 - Z above the
// undisturbed surface, and leaves, undeflected, from the rut's floor (the soil does not recover), so
// x_front = sqrt(R^2 - h^2), x_rear = -sqrt(R^2 - (h + Z)^2), with DR_0 the deflection below the hub
// and Z the sinkage; on a hard surface the static tyre is symmetric and the offset is 0.
TEST(SpokeContactOffset, RecoveredFromEverySampleAndAheadOnSoftSoil) {
  const SpokeModel m = model();
  const double R = m.tyre().radius_m;
  for (double s : {-0.3, 0.1, 0.5}) {
    for (double a : {0.0, 10.0}) {
      std::vector<SpokeSample> p;
      const TyreForces f = m.evaluate_profile(point(s, a), p);
      ASSERT_EQ(f.status, SolveStatus::ok);
      ASSERT_TRUE(f.contact_offset_m.has_value());
      const double xc = *f.contact_offset_m;
      double x_min = 1e300, x_max = -1e300, mz_below_hub = 0.0, dr_below_hub = 0.0, theta_below_hub = 1e300;
      for (const SpokeSample& q : p) {
        if (std::abs(q.theta_rad) < std::abs(theta_below_hub)) {
          theta_below_hub = q.theta_rad;
          dr_below_hub = q.radial_deflection_m;
        }
        const double tip = (R - q.radial_deflection_m) * std::sin(q.theta_rad) + q.eta_x_m * std::cos(q.theta_rad);
        // Both sides are the same sum of terms of 0.1-0.2 m: equal to rounding, 1e-12 m.
        EXPECT_NEAR(tip - q.x_m, xc, 1e-12) << "s " << s << " a " << a << " theta " << q.theta_rad;
        x_min = std::min(x_min, q.x_m);
        x_max = std::max(x_max, q.x_m);
        mz_below_hub += tip * q.fy_N - q.eta_y_m * q.fx_N;
      }
      EXPECT_NEAR(0.5 * (x_min + x_max), 0.0, 1e-12);  // x_m is measured from the middle of the line
      // Sums of 30-40 spoke moments of up to 100 N m each: 1e-9 N m of rounding.
      EXPECT_NEAR(mz_below_hub, *f.mz_Nm + *f.fy_N * xc, 1e-9) << "s " << s << " a " << a;
      ASSERT_TRUE(f.sinkage_m.has_value());
      const double z = *f.sinkage_m, h = R - dr_below_hub - z;
      const double x_front = std::sqrt(R * R - h * h), x_rear = -std::sqrt(R * R - (h + z) * (h + z));
      // 10 %: the spokes are 1.5 deg apart (11 mm of tread) and the tips move by eta_x.
      EXPECT_NEAR(xc, 0.5 * (x_front + x_rear), 0.1 * 0.5 * (x_front + x_rear)) << "s " << s << " a " << a;
      EXPECT_GT(xc, 0.0) << "s " << s << " a " << a;
      // evaluate() reports the same offset as the profile (both stop on the same load tolerance).
      EXPECT_NEAR(*m.evaluate(point(s, a)).contact_offset_m, xc, 1e-4);
    }
  }
  const SpokeModel hard = model(test::shipped_soil("concrete-dry"));
  for (double load : {2e3, 5.2e3, 12e3}) {
    std::vector<SpokeSample> p;
    const TyreForces f = hard.evaluate_static_profile(load, p);
    ASSERT_EQ(f.status, SolveStatus::ok);
    // Mirror spokes at +-(k + 1/2) dtheta: the offset is 0 to the rounding of the tip positions.
    EXPECT_NEAR(*f.contact_offset_m, 0.0, 1e-15) << "load " << load;
  }
}

// K1, K4 and K5 are per radian of arc, so the spoke spacing is a numerical choice: the shipped
// 1.5 deg gives the forces of a 0.25 deg spacing within 0.5 % of the peak force, on soil and on a
// hard surface, driving, braking and cornering.
TEST(SpokeSpacing, ForcesConvergeAsTheSpacingShrinks) {
  for (const Soil& soil : {table41_soil(), test::shipped_soil("concrete-dry")}) {
    TyreSpec fine_spec = table41_tyre();
    fine_spec.spoke.spacing_rad = 0.25 * kDeg;
    const SpokeModel shipped = model(soil), fine(SpokeModel::params_from(fine_spec, soil), soil);
    const double peak = std::abs(*fine.evaluate(point(0.0, 60.0)).fy_N);
    for (const OperatingPoint& op : {point(0.1, 0.0), point(-0.2, 0.0), point(0.0, 10.0), point(0.2, 5.0), point(0.0, 2.0)}) {
      const TyreForces a = shipped.evaluate(op), b = fine.evaluate(op);
      EXPECT_NEAR(*a.fx_N, *b.fx_N, 0.005 * peak) << soil.name << " s " << op.slip << " alpha " << op.slip_angle_rad;
      EXPECT_NEAR(*a.fy_N, *b.fy_N, 0.005 * peak) << soil.name << " s " << op.slip << " alpha " << op.slip_angle_rad;
    }
  }
}

TEST(SpokeParams, InvalidParameterThrowsNamingField) {
  SpokeParams p = SpokeModel::params_from(table41_tyre(), table41_soil());
  p.stiffness.radial_force_max_N_per_rad = -1.0;
  try {
    SpokeModel m(p, table41_soil());
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("K1"), std::string::npos);
  }
}

// The spoke model refuses what the tyre and soil files' rules refuse, at the same bounds (one
// copy of each rule, tyre/tyre_spec_fields.h): for every field it takes, the nearest value outside
// each bound throws naming the field, and the nearest value inside builds a model.
TEST(SpokeParams, RefusesWhatTheFilesRefuseAtTheSameBounds) {
  const Soil& loam = test::shipped_soil("sandy-loam-table-4.1");
  const int probes = test::expect_refused_outside_bounds(
      kTyreSpecFields, test::shipped_tyre("7.50x18-table-4.1"),
      [](const Field<TyreSpec>& f) { return f.section == "spoke" || f.is("unloaded_radius") || f.is("contact_width"); },
      "spoke model", [&](const TyreSpec& spec) { SpokeModel(SpokeModel::params_from(spec, loam), loam); });
  EXPECT_EQ(probes, 2 * 8 + 4);  // radius, width and K1, K2, K4, K5, K6, K7 one bound each; the spacing two
  // The message, from the rule as written: [pi/1000, 10 deg] in SI, the value 1e-9 rad below it.
  SpokeParams p;
  p.stiffness.spacing_rad = M_PI / 1000.0 - 1e-9;
  try {
    SpokeModel m(p, loam);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "spoke model: spoke.spacing (d theta) = 0.00314159165: must be in [0.00314159265, 0.174532925]");
  }
  // A hard surface's friction coefficient, (0, 3] in the soil file.
  for (const test::BoundProbe& b : test::bound_probes(soil_field("friction_coefficient").range)) {
    const Soil hard = test::hard_soil(b.value);
    if (b.allowed) {
      EXPECT_NO_THROW(SpokeModel(SpokeParams{}, hard)) << b.value;
    } else {
      EXPECT_THROW(SpokeModel(SpokeParams{}, hard), std::invalid_argument) << b.value;
    }
  }
}

TEST(SpokeAxleTorque, IsTheMomentOfTheTipForcesAboutTheHub) {
  // r x f over the profile's spokes: the tip lies (R - DR) cos(theta) below the hub and x_m +
  // offset ahead of it; only the tangential K4 eta_x has a moment (the radial forces pass through
  // the hub). Checked on soft soil and on a hard surface, driving and braking.
  for (const Soil& soil : {table41_soil(), test::shipped_soil("concrete-dry")}) {
    const SpokeModel m = model(soil);
    for (double s : {-0.2, 0.0, 0.15}) {
      std::vector<SpokeSample> p;
      const TyreForces f = m.evaluate_profile(point(s, 5.0), p);
      double moment = 0.0;
      for (const SpokeSample& q : p) {
        const double x = q.x_m + f.contact_offset_m.value_or(0.0);
        const double depth = (m.params().radius_m - q.radial_deflection_m) * std::cos(q.theta_rad);
        moment += -depth * q.fx_N - x * q.fz_N;  // about +y, the forward spin
      }
      EXPECT_NEAR(*f.axle_torque_Nm, -moment, 1e-9 * 5.2e3) << soil.name << " s=" << s;
    }
  }
}

using offroad::test::towed_slip;

TEST(SpokeAxleTorque, TowedOnHardGroundRollsAtTheRadiusOfADeflectedTyre) {
  // A deflected pneumatic tyre rolls freely at about R_e = R - delta/3 (the tread is nearly
  // inextensible, so it travels 2 pi R_e a turn, between the loaded and unloaded radii): eq. 4.8
  // with R then gives s = 1 - R_e/R = delta/(3R) for a towed wheel, not zero.
  const SpokeModel m = model(test::shipped_soil("concrete-dry"));
  const double R = m.params().radius_m;
  for (double load : {2.6e3, 5.2e3, 10.4e3}) {
    const double s0 = towed_slip(m, load);
    const TyreForces f = m.evaluate(point(s0, 0.0, load));
    ASSERT_TRUE(f.tyre_deflection_m.has_value());
    EXPECT_NEAR(s0, *f.tyre_deflection_m / (3.0 * R), 0.1 * *f.tyre_deflection_m / (3.0 * R)) << "load " << load;
    EXPECT_NEAR(*f.fx_N, 0.0, 1e-3 * load) << "load " << load;  // no compaction on a hard surface
  }
}

TEST(SpokeAxleTorque, TowedWheelOnSoilDragsWithItsRollingResistanceNearFreeRolling) {
  // A towed wheel supplies no torque: its soil shear gives no moment about the axle, and its net
  // force is the compaction drag of the radial spoke forces, sum f_r sin(theta) (eq. 5.11). It runs
  // near the free-rolling slip of its deflected carcass, delta/(3R) (the test above).
  const SpokeModel m = model();
  const double s0 = towed_slip(m, 5.2e3);
  const TyreForces f = m.evaluate(point(s0, 0.0));
  ASSERT_TRUE(f.tyre_deflection_m.has_value());
  EXPECT_NEAR(s0, *f.tyre_deflection_m / (3.0 * m.params().radius_m), 0.02);
  EXPECT_LT(*f.fx_N, 0.0);
  // Net = sum K4 eta_x cos - sum f_r sin. The torque is sum K4 eta_x (R - DR) + sum eta_x cos fz
  // (the tip forces of eq. 5.25 about the hub), so at zero torque the K4 eta_x part of Fx vanishes
  // only up to the weighting cos(theta) against (R - DR)/R: the patch reaches theta = 35 deg on this
  // soil (cos 0.82), and the tangential forces of its two ends, of opposite signs, are weighted
  // differently by up to 10 %.
  EXPECT_NEAR(*f.fx_N, -*f.rolling_resistance_N, 0.10 * *f.rolling_resistance_N);
}

}  // namespace
}  // namespace offroad::tyre
