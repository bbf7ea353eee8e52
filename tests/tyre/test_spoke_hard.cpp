// Tests of the Sharp and El-Nashar spoke model on a rigid surface (tyre/spoke_hard.h, seed 2.1.4).
#include "tyre/spoke_hard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace offroad::tyre {
namespace {

constexpr double kDeg = M_PI / 180.0;

OperatingPoint point(double slip, double alpha_deg, double load_N = 5.2e3) {
  OperatingPoint op;
  op.slip = slip;
  op.slip_angle_rad = alpha_deg * kDeg;
  op.load_N = load_N;
  return op;
}

// The static tyre pressed onto the plane: deflection largest at the centre, symmetric; no net Fx.
TEST(SpokeHardStatic, SymmetricDeflectionLargestAtCentre) {
  std::vector<SpokeSample> p;
  const TyreForces f = hard_surface_spoke_static(SpokeTyre{}, 0.8, 5.2e3, &p);
  ASSERT_EQ(f.status, SolveStatus::ok);
  EXPECT_NEAR(*f.fz_N, 5.2e3, 1e-4 * 5.2e3);
  const size_t n = p.size();
  ASSERT_GE(n, 6u);
  for (size_t i = 0; i < n; ++i)
    EXPECT_NEAR(p[i].radial_deflection_m, p[n - 1 - i].radial_deflection_m, 1e-12);
  for (size_t i = 0; i + 1 < n / 2; ++i) EXPECT_LT(p[i].radial_deflection_m, p[i + 1].radial_deflection_m);
  EXPECT_NEAR(*f.fx_N, 0.0, 1e-6 * 5.2e3);
}

// Eq. 2.56: on the plane the undeflected spoke meets the surface at +-theta1, so the contact is
// symmetric about the wheel centre when rolling straight at the slip of free rolling; with the
// seed's stiff spokes (K1 K2 = 307 kN/m each) the deflection at 5.2 kN is about 2 mm.
TEST(SpokeHardRolling, DeflectionAndContactFromSpokeStiffness) {
  std::vector<SpokeSample> p;
  const TyreForces f = hard_surface_spoke_forces(SpokeTyre{}, 0.8, point(0.0, 0.0), nullptr, &p);
  ASSERT_EQ(f.status, SolveStatus::ok);
  double dr = 0.0;
  for (const SpokeSample& s : p) dr = std::max(dr, s.radial_deflection_m);
  // Closed form of the linearised sum W = (k/dtheta)(4/3) delta sqrt(2 delta/R): 2.2 mm; the
  // exponential law softens it a little: within 25 %.
  EXPECT_NEAR(dr, 2.2e-3, 0.25 * 2.2e-3);
  EXPECT_NEAR(*f.contact_length_m, 2.0 * std::sqrt(2.0 * dr * 0.42), 0.2 * *f.contact_length_m);
}

// Tip sliding: the resultant in-plane force never exceeds mu times the load; a locked wheel
// slides everywhere, so the resultant is exactly mu W along (-1, tan alpha).
TEST(SpokeHardRolling, FrictionBoundsTheResultantAndLockedWheelSlides) {
  for (double mu : {0.3, 0.8}) {
    for (double s : {-0.9, -0.2, 0.0, 0.2, 0.95}) {
      for (double a : {0.0, 5.0, 30.0}) {
        const TyreForces f = hard_surface_spoke_forces(SpokeTyre{}, mu, point(s, a));
        ASSERT_EQ(f.status, SolveStatus::ok);
        EXPECT_LE(std::hypot(*f.fx_N, *f.fy_N), mu * *f.fz_N * (1.0 + 1e-9));
      }
    }
    const double a = 20.0;
    const TyreForces locked = hard_surface_spoke_forces(SpokeTyre{}, mu, point(-1.0, a));
    ASSERT_EQ(locked.status, SolveStatus::ok);
    EXPECT_NEAR(std::hypot(*locked.fx_N, *locked.fy_N), mu * *locked.fz_N, 1e-9 * *locked.fz_N);
    EXPECT_NEAR(*locked.fy_N / *locked.fx_N, -std::tan(a * kDeg), 1e-9);
  }
}

// Fig. 5.6: on the hard surface Fy rises with slip angle, bounded by mu W, and saturates: the
// rise from 20 to 30 deg is smaller than that from 1 to 10 deg (below about 10 deg most tips
// stick and Fy follows tan(alpha), slightly convex). It is odd in alpha.
TEST(SpokeHardRolling, LateralForceRisesAndSaturatesBelowFriction) {
  const double mu = 0.8;
  std::vector<double> fy;
  for (double a = 1.0; a <= 30.0; a += 1.0) {
    const TyreForces f = hard_surface_spoke_forces(SpokeTyre{}, mu, point(0.0, a));
    ASSERT_EQ(f.status, SolveStatus::ok);
    fy.push_back(*f.fy_N);
    EXPECT_LT(*f.fy_N, mu * *f.fz_N);
    const TyreForces g = hard_surface_spoke_forces(SpokeTyre{}, mu, point(0.0, -a));
    EXPECT_NEAR(*g.fy_N, -*f.fy_N, 1e-9 * std::abs(*f.fy_N));
  }
  for (size_t i = 1; i < fy.size(); ++i) EXPECT_GT(fy[i], fy[i - 1]) << "alpha " << i + 1;
  EXPECT_LT(fy[29] - fy[19], fy[9] - fy[0]);
}

// Contact offset (docs, interpretation 6): 0 for the static tyre by symmetry; rolling, the tip
// position ahead of the wheel centre less x_m gives it back for every sample.
TEST(SpokeHardContactOffset, ZeroWhenStaticAndRecoveredFromProfileWhenRolling) {
  const SpokeTyre t;
  for (double load : {1e3, 5.2e3, 15e3}) {
    const TyreForces f = hard_surface_spoke_static(t, 0.8, load);
    ASSERT_EQ(f.status, SolveStatus::ok);
    EXPECT_NEAR(*f.contact_offset_m, 0.0, 1e-15) << "load " << load;  // mirror spokes, rounding only
  }
  for (double s : {-0.3, 0.0, 0.2}) {
    std::vector<SpokeSample> p;
    const TyreForces f = hard_surface_spoke_forces(t, 0.8, point(s, 5.0), nullptr, &p);
    ASSERT_EQ(f.status, SolveStatus::ok);
    for (const SpokeSample& q : p) {
      const double tip =
          (t.radius_m - q.radial_deflection_m) * std::sin(q.theta_rad) + q.eta_x_m * std::cos(q.theta_rad);
      EXPECT_NEAR(tip - q.x_m, *f.contact_offset_m, 1e-12);  // the same sums: rounding, 1e-12 m
    }
    // The stiff spokes deflect ~2 mm: the patch is nearly symmetric about the hub, within 1 cm.
    EXPECT_LT(std::abs(*f.contact_offset_m), 0.01) << "s " << s;
  }
}

}  // namespace
}  // namespace offroad::tyre
