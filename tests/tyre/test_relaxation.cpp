#include "tyre/relaxation.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace offroad::tyre;

namespace {
TyreForces steady(double fx, double fy, double mz) {
  TyreForces f;
  f.fx_N = fx;
  f.fy_N = fy;
  f.mz_Nm = mz;
  f.fz_N = 5000.0;
  return f;
}
}  // namespace

TEST(Relaxation, StepResponseIsEq213) {
  RelaxationLag lag({0.5, 1.0});
  const TyreForces target = steady(1000.0, 2000.0, -50.0);
  double x = 0.0;
  for (int i = 0; i < 1000; ++i) {
    lag.apply(target, 0.002);
    x += 0.002;
  }
  // F = F_ss (1 - exp(-x / l_r)) after 2 m of travel; the exponential update is exact for any step.
  EXPECT_NEAR(lag.fx_N(), 1000.0 * (1.0 - std::exp(-x / 0.5)), 1e-9);
  EXPECT_NEAR(lag.fy_N(), 2000.0 * (1.0 - std::exp(-x / 1.0)), 1e-9);
  EXPECT_NEAR(lag.mz_Nm(), -50.0 * (1.0 - std::exp(-x / 1.0)), 1e-10);
}

TEST(Relaxation, TimeConstantIsRelaxationLengthOverSpeed) {
  // Section 2.1.2: l_r = 1 m, U = 1.5 m/s gives T = l_r/U = 0.667 s (break frequency 1.5 rad/s).
  RelaxationLag lag({1.0, 1.0});
  const double u = 1.5, t_constant = 1.0 / 1.5, steps = 1000;
  const double dt = t_constant / steps;
  for (int i = 0; i < steps; ++i) lag.apply(steady(0.0, 100.0, 0.0), u * dt);
  EXPECT_NEAR(lag.fy_N(), 100.0 * (1.0 - std::exp(-1.0)), 1e-9);  // 63.2 % after one time constant
}

TEST(Relaxation, StandingStillHoldsTheForce) {
  RelaxationLag lag({0.5, 1.0});
  lag.reset(300.0, -200.0, 10.0);
  const TyreForces out = lag.apply(steady(0.0, 0.0, 0.0), 0.0);
  EXPECT_EQ(*out.fx_N, 300.0);
  EXPECT_EQ(*out.fy_N, -200.0);
  EXPECT_EQ(*out.mz_Nm, 10.0);
  EXPECT_EQ(*out.fz_N, 5000.0);  // passes through
}

TEST(Relaxation, UndefinedQuantitiesStayUndefined) {
  RelaxationLag lag({0.5, 1.0});
  TyreForces lateral_only;
  lateral_only.fy_N = 100.0;
  const TyreForces out = lag.apply(lateral_only, 0.1);
  EXPECT_FALSE(out.fx_N.has_value());
  EXPECT_FALSE(out.mz_Nm.has_value());
  EXPECT_NEAR(*out.fy_N, 100.0 * (1.0 - std::exp(-0.1)), 1e-12);
}
