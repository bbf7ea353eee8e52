// Trends the seed reports, checked on every closed-form and strip model of issue 2 (the spoke and
// simple models have their own tests). Tables: Table 4.1 soil and tyre at 5.2 kN unless stated.
#include <gtest/gtest.h>

#include "shear_part.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "tyre/model_registry.h"
#include "tests/support/shipped.h"

using namespace offroad::tyre;
using offroad::test::shear_fx;
using offroad::test::table41_soil;
using offroad::test::table41_tyre;

namespace {
const double kDeg = std::numbers::pi / 180.0;

std::unique_ptr<TyreModel> make(const std::string& name, const Soil& soil = table41_soil()) {
  return find_model(name)->make(table41_tyre(), soil);
}

// Models whose forces come from combined slip through the contact patch.
const std::vector<std::string> kCombinedModels = {"grecenko", "extended", "jurkat-brady"};
const std::vector<std::string> kAllModels = {"empirical", "grecenko", "schwanghart", "jurkat-brady", "extended"};

const Soil& dry_sand() { return offroad::test::shipped_soil("dry-sand-lll"); }  // Wong's dry sand (LLL), K = 2.5 cm
}  // namespace

TEST(ModelTrends, ZeroSlipAndZeroSlipAngleGiveNoHorizontalForce) {
  for (const std::string& name : kAllModels) {
    const TyreForces f = make(name)->evaluate({0.0, 0.0, 5200.0, 1.0});
    if (f.fx_N) {
      EXPECT_EQ(shear_fx(f), 0.0) << name;
    }
    EXPECT_EQ(*f.fy_N, 0.0) << name;
  }
}

TEST(ModelTrends, LateralForceIsOddInSlipAngle) {
  for (const std::string& name : kAllModels) {
    const auto m = make(name);
    for (double s : {-0.3, 0.0, 0.2}) {
      const TyreForces plus = m->evaluate({s, 12.0 * kDeg, 5200.0, 1.0});
      const TyreForces minus = m->evaluate({s, -12.0 * kDeg, 5200.0, 1.0});
      EXPECT_EQ(*plus.fy_N, -*minus.fy_N) << name << " s=" << s;
      EXPECT_GT(*plus.fy_N, 0.0) << name << " s=" << s;
      if (plus.fx_N) {
        EXPECT_EQ(shear_fx(plus), shear_fx(minus)) << name;
      }
    }
  }
}

TEST(ModelTrends, LongitudinalForceFallsAsSlipAngleGrows) {
  // Section 7.3 / Fig. 7.6 (and Krick's measurements, 2.1.1).
  for (const std::string& name : kCombinedModels) {
    for (const Soil& soil : {table41_soil(), dry_sand()}) {
      const auto m = make(name, soil);
      double last = 1e30;
      for (double a = 0.0; a <= 45.0; a += 5.0) {
        const double fx = shear_fx(m->evaluate({0.2, a * kDeg, 5200.0, 1.0}));
        EXPECT_LT(fx, last) << name << " alpha=" << a;
        last = fx;
      }
    }
  }
}

TEST(ModelTrends, LateralForceFallsAsSlipGrows) {
  // Section 7.4 / Fig. 7.11: more of the soil strength goes into the longitudinal force.
  std::vector<std::string> models = kCombinedModels;
  models.push_back("empirical");
  for (const std::string& name : models) {
    const auto m = make(name);
    double last = 1e30;
    for (double s = 0.0; s <= 0.9; s += 0.1) {
      const double fy = *m->evaluate({s, 10.0 * kDeg, 5200.0, 1.0}).fy_N;
      EXPECT_LT(fy, last) << name << " s=" << s;
      last = fy;
    }
  }
}

TEST(ModelTrends, BrakingGivesMoreLateralForceThanTraction) {
  // Section 7.4 / Fig. 7.15, at the same |s| and alpha.
  for (const std::string& name : kCombinedModels) {
    const auto m = make(name);
    for (double s : {0.1, 0.3, 0.6}) {
      for (double a : {5.0, 15.0, 30.0}) {
        const double drive = *m->evaluate({s, a * kDeg, 5200.0, 1.0}).fy_N;
        const double brake = *m->evaluate({-s, a * kDeg, 5200.0, 1.0}).fy_N;
        EXPECT_GT(brake, drive) << name << " |s|=" << s << " alpha=" << a;
      }
    }
  }
}

TEST(ModelTrends, LateralForceGrowsWithSlipAngleWithoutPeakOnSoftSoil) {
  // Schwanghart's loose-soil finding (section 2.1.1): no peak up to 30 deg.
  for (const std::string& name : kAllModels) {
    const auto m = make(name, dry_sand());
    double last = -1.0;
    for (double a = 1.0; a <= 30.0; a += 1.0) {
      const double fy = *m->evaluate({0.0, a * kDeg, 5200.0, 1.0}).fy_N;
      EXPECT_GT(fy, last) << name << " alpha=" << a;
      last = fy;
    }
  }
}

TEST(ModelTrends, FiniteOverTheWholeOperatingRange) {
  const Soil& concrete = offroad::test::shipped_soil("concrete-dry");
  for (const std::string& name : kAllModels) {
    for (const Soil& soil : {table41_soil(), dry_sand(), concrete}) {
      const auto m = make(name, soil);
      for (double s = -1.0; s <= 1.0; s += 0.05) {
        for (double a = 0.0; a <= 45.0; a += 5.0) {
          for (double w : {1e3, 5.2e3, 15e3}) {
            const TyreForces f = m->evaluate({s, a * kDeg, w, 1.0});
            ASSERT_EQ(f.status, SolveStatus::ok) << name << " s=" << s << " a=" << a << " W=" << w;
            if (f.fx_N) {
              ASSERT_TRUE(std::isfinite(shear_fx(f))) << name;
            }
            ASSERT_TRUE(std::isfinite(*f.fy_N)) << name;
            ASSERT_EQ(*f.fz_N, w) << name;
          }
        }
      }
    }
  }
}
