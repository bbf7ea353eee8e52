#include "tyre/jurkat_brady.h"

#include <gtest/gtest.h>

#include "shear_part.h"

#include <cmath>
#include <numbers>

#include "tyre/slip_kinematics.h"
#include "tests/support/shipped.h"

using namespace offroad::tyre;
using offroad::test::shear_fx;
using offroad::test::table41_soil;
using offroad::test::table41_tyre;

namespace {
const double kDeg = std::numbers::pi / 180.0;
constexpr double kB = 0.204, kL = 0.36, kCx = 2950e3, kCy = 1115e3;

// The road model of eq. 2.50-2.53 with friction as the only limit, written out: the elastic
// triangle up to lambda_s = mu sigma / |tau_e'| (eq. 2.49), then mu sigma along the kinematic
// displacement (eq. 2.52 / 2.53).
std::pair<double, double> road_model(double mu, const OperatingPoint& op, double cx = kCx, double cy = kCy) {
  const KinematicGradient g = kinematic_gradient(op.slip, op.slip_angle_rad);
  const double ex = cx * g.gx, ey = cy * g.gy, grad = std::hypot(ex, ey), gn = std::hypot(g.gx, g.gy);
  if (gn == 0.0) return {0.0, 0.0};
  const double sigma = op.load_N / (kB * kL);
  const double ls = std::min(kL, mu * sigma / grad);
  const double sliding = mu * sigma * (kL - ls);
  return {kB * (ex * ls * ls / 2.0 + sliding * g.gx / gn), kB * (ey * ls * ls / 2.0 + sliding * g.gy / gn)};
}

// Dugoff, Fancher and Segel's closed form, written from its own definition: stiffnesses
// C_s = C'x b l^2 / 2 and C_alpha = C'y b l^2 / 2 (the force of the triangular elastic stress),
// L = mu W / (2 sqrt((C_s gx)^2 + (C_alpha gy)^2)), f(L) = L (2 - L) for L < 1 else 1,
// Fx = C_s gx f(L), Fy = C_alpha gy f(L).
std::pair<double, double> dugoff(double mu, const OperatingPoint& op, double cx = kCx, double cy = kCy) {
  const KinematicGradient g = kinematic_gradient(op.slip, op.slip_angle_rad);
  const double cs = cx * kB * kL * kL / 2.0, ca = cy * kB * kL * kL / 2.0;
  const double demand = std::hypot(cs * g.gx, ca * g.gy);
  if (demand == 0.0) return {0.0, 0.0};
  const double lam = mu * op.load_N / (2.0 * demand);
  const double f = lam < 1.0 ? lam * (2.0 - lam) : 1.0;
  return {cs * g.gx * f, ca * g.gy * f};
}

// The shipped dry concrete: a hard surface of mu = 0.8, K = 1 mm.
const Soil& concrete() { return offroad::test::shipped_soil("concrete-dry"); }

// The shipped 7.50 x 18 tyre's parameters (b, l, C'x, C'y of kB, kL, kCx, kCy above).
JurkatBradyParams shipped_params() { return JurkatBradyModel::params_from(table41_tyre(), table41_soil()); }

// A soil so strong that only rubber friction (mu sigma, eq. 2.47 via eq. 2.17) limits the stress:
// the loam with its shear strength made unlimited and its rubber friction made pure Coulomb mu,
// the limit in which the model must become the road model.
Soil very_strong_soil(double mu) {
  Soil s = table41_soil();
  s.cohesion_Pa = 1e12;
  s.shear_deformation_modulus_m = 1e-6;
  s.adhesion_Pa = 0.0;
  s.rubber_friction_angle_rad = std::atan(mu);
  return s;
}
}  // namespace

TEST(JurkatBrady, OnAHardRoadItIsTheRoadModelOfEq250To253) {
  const JurkatBradyModel m(shipped_params(), concrete());
  for (double s : {-0.8, -0.3, -0.05, 0.0, 0.02, 0.1, 0.4, 0.95}) {
    for (double a : {0.0, 1.0, 4.0, 12.0, 30.0}) {
      const OperatingPoint op{s, a * kDeg, 5200.0, 1.0};
      const TyreForces f = m.evaluate(op);
      const auto [fx, fy] = road_model(0.8, op);
      EXPECT_NEAR(shear_fx(f), fx, 1e-9 * 5200.0) << "s=" << s << " a=" << a;
      EXPECT_NEAR(*f.fy_N, fy, 1e-9 * 5200.0) << "s=" << s << " a=" << a;
    }
  }
}

TEST(JurkatBrady, WithEqualStiffnessesOnAHardRoadItIsDugoffsClosedForm) {
  // With C'x = C'y the elastic stress and the kinematic displacement point the same way, and the
  // model is Dugoff, Fancher and Segel's closed form exactly.
  JurkatBradyParams p = shipped_params();
  p.lateral_stiffness_N_per_m3 = p.longitudinal_stiffness_N_per_m3;
  const JurkatBradyModel m(p, concrete());
  for (double s : {-0.8, -0.3, 0.0, 0.02, 0.1, 0.4, 0.95}) {
    for (double a : {0.0, 1.0, 4.0, 12.0, 30.0}) {
      const OperatingPoint op{s, a * kDeg, 5200.0, 1.0};
      const TyreForces f = m.evaluate(op);
      const auto [fx, fy] = dugoff(0.8, op, kCx, kCx);
      EXPECT_NEAR(shear_fx(f), fx, 1e-9 * 5200.0) << "s=" << s << " a=" << a;
      EXPECT_NEAR(*f.fy_N, fy, 1e-9 * 5200.0) << "s=" << s << " a=" << a;
    }
  }
}

TEST(JurkatBrady, PureSlipOnAHardRoadIsDugoffsClosedForm) {
  // Along either axis the directions coincide whatever the stiffnesses.
  const JurkatBradyModel m(shipped_params(), concrete());
  for (double x : {0.01, 0.05, 0.2, 0.7}) {
    const OperatingPoint drive{x, 0.0, 5200.0, 1.0}, turn{0.0, std::atan(x), 5200.0, 1.0};
    EXPECT_NEAR(shear_fx(m.evaluate(drive)), dugoff(0.8, drive).first, 1e-9 * 5200.0);
    EXPECT_NEAR(*m.evaluate(turn).fy_N, dugoff(0.8, turn).second, 1e-9 * 5200.0);
  }
}

TEST(JurkatBrady, OnAVeryStrongSoilItIsTheRoadModel) {
  const JurkatBradyModel m(shipped_params(), very_strong_soil(0.7));
  for (double s : {-0.5, 0.05, 0.3}) {
    for (double a : {2.0, 8.0, 20.0}) {
      const OperatingPoint op{s, a * kDeg, 5200.0, 1.0};
      const TyreForces f = m.evaluate(op);
      const auto [fx, fy] = road_model(0.7, op);
      // The soil's shear still rises over the first ~1e-5 m of the patch (K = 1e-6 m).
      EXPECT_NEAR(shear_fx(f), fx, 1e-4 * 5200.0) << "s=" << s << " a=" << a;
      EXPECT_NEAR(*f.fy_N, fy, 1e-4 * 5200.0) << "s=" << s << " a=" << a;
    }
  }
}

TEST(JurkatBrady, SoilShearIsAnExtraFailureModeThatOnlyLowersTheForce) {
  // Same rubber friction, with and without the soil's shear limit (eq. 2.49).
  // The Table 4.1 loam with the road's rubber friction (no adhesion, tan(delta_f) = 0.8) in place of
  // the loader's adhesion = c and delta_f = phi, so that the road model is the same bound.
  Soil soft = table41_soil();
  soft.adhesion_Pa = 0.0;
  soft.rubber_friction_angle_rad = std::atan(0.8);
  const JurkatBradyModel on_soil(shipped_params(), soft);
  for (double s : {-0.4, 0.05, 0.2, 0.6}) {
    for (double a : {0.0, 5.0, 15.0, 40.0}) {
      const OperatingPoint op{s, a * kDeg, 5200.0, 1.0};
      const TyreForces f = on_soil.evaluate(op);
      const auto [fx, fy] = road_model(0.8, op);
      EXPECT_LE(std::hypot(shear_fx(f), *f.fy_N), std::hypot(fx, fy) * (1.0 + 1e-12)) << "s=" << s << " a=" << a;
    }
  }
}

TEST(JurkatBrady, LockedWheelSlidesAtTheLimit) {
  const JurkatBradyModel m(shipped_params(), concrete());
  const TyreForces f = m.evaluate({-1.0, 10.0 * kDeg, 5200.0, 1.0});
  EXPECT_NEAR(std::hypot(shear_fx(f), *f.fy_N), 0.8 * 5200.0, 1e-9);
  EXPECT_NEAR(std::atan2(*f.fy_N, -shear_fx(f)), 10.0 * kDeg, 1e-12);
}
