// Every shipped parameter file loads and validates, and every tyre model gives finite forces with
// no unreported solver failure on every shipped soil over the operating range.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <sstream>
#include <string>

#include "scenarios/spec/parameter_files.h"
#include "tyre/model_registry.h"

namespace fs = std::filesystem;
using namespace offroad;

namespace {
std::vector<fs::path> shipped(const std::string& folder) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(OFFROAD_SOURCE_DIR) / "scenarios" / folder))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}
}  // namespace

TEST(ShippedFiles, EverySoilTyreAndTractorFileValidatesAndIsNamedLikeItsFile) {
  for (const std::string folder : {"soils", "tyres", "tractors", "trailers"}) {
    const auto files = shipped(folder);
    EXPECT_FALSE(files.empty()) << folder;
    for (const fs::path& f : files) {
      std::string what;
      ASSERT_NO_THROW(what = scenarios::check_file(f.string())) << f;
      std::string quoted_stem = f.stem().string();
      quoted_stem.insert(quoted_stem.begin(), '\'');
      quoted_stem.push_back('\'');
      EXPECT_NE(what.find(quoted_stem), std::string::npos) << f << ": " << what;
    }
  }
}

TEST(ShippedFiles, TheCatalogueHasTheSeedsSoilWongsTableAndHardSurfaces) {
  const auto soils = scenarios::list_catalog("soil");
  EXPECT_EQ(soils.size(), 1u + 21u + 4u + 1u);  // Table 4.1, 21 rows of Wong's table, 4 hard surfaces, the tilt table's platform
  const tyre::Soil table41 = scenarios::load_soil("sandy-loam-table-4.1");
  EXPECT_DOUBLE_EQ(table41.cohesion_Pa, 4.0e3);
  EXPECT_DOUBLE_EQ(table41.frictional_modulus, 1515e3);
  EXPECT_NEAR(table41.friction_angle_rad, 29.0 * std::numbers::pi / 180.0, 1e-15);
  const tyre::Soil concrete = scenarios::load_soil("concrete-dry");
  EXPECT_TRUE(concrete.is_hard);
  EXPECT_DOUBLE_EQ(concrete.friction_coefficient, 0.8);
}

TEST(ShippedFiles, TheDefaultTyreIsTable41) {
  const tyre::TyreSpec t = scenarios::load_tyre("7.50x18-table-4.1");
  const tyre::TyreSpec defaults;
  EXPECT_DOUBLE_EQ(t.contact_width_m, 0.204);
  EXPECT_DOUBLE_EQ(t.contact_length_m, 0.36);
  EXPECT_DOUBLE_EQ(t.longitudinal_stiffness_N_per_m3, 2950e3);
  EXPECT_DOUBLE_EQ(t.lateral_stiffness_N_per_m3, 1115e3);
  // The struct's defaults and the shipped file say the same thing.
  EXPECT_DOUBLE_EQ(t.unloaded_radius_m, defaults.unloaded_radius_m);
  EXPECT_DOUBLE_EQ(t.spoke.radial_force_max_N_per_rad, defaults.spoke.radial_force_max_N_per_rad);
  EXPECT_DOUBLE_EQ(t.spoke.radial_shape_per_m, defaults.spoke.radial_shape_per_m);
  EXPECT_DOUBLE_EQ(t.spoke.circumferential_N_per_m_per_rad, defaults.spoke.circumferential_N_per_m_per_rad);
  EXPECT_DOUBLE_EQ(t.spoke.lateral_N_per_m_per_rad, defaults.spoke.lateral_N_per_m_per_rad);
  EXPECT_DOUBLE_EQ(t.spoke.lateral_softening, defaults.spoke.lateral_softening);
  EXPECT_DOUBLE_EQ(t.spoke.lateral_softening_exponent, defaults.spoke.lateral_softening_exponent);
  EXPECT_NEAR(t.spoke.spacing_rad, defaults.spoke.spacing_rad, 1e-17);
  EXPECT_DOUBLE_EQ(t.empirical.lateral_force_coefficient_max, defaults.empirical.lateral_force_coefficient_max);
}

// Section 5.3 chose the spoke stiffnesses to match the tyre's hard-ground behaviour; the shipped
// tyres are calibrated so (docs/models.md 10.6). The expected values are each file's own data, not
// the model: on dry concrete at the file's rated load the spoke tyre deflects the file's deflection
// (10 %), its contact is the file's contact length (15 %), and its cornering stiffness is the strip
// models' C'y b l^2 / 2 (eq. 4.13/4.14; 25 %).
TEST(ShippedFiles, EverySpokeTyreIsCalibratedOnHardGround) {
  const tyre::Soil concrete = scenarios::load_soil("concrete-dry");
  const tyre::ModelInfo* spoke = tyre::find_model("spoke");
  ASSERT_NE(spoke, nullptr);
  for (const fs::path& f : shipped("tyres")) {
    const tyre::TyreSpec t = scenarios::load_tyre(f.string());
    const auto m = spoke->make(t, concrete);
    const double w = t.rated_load_N, da = 0.5 * std::numbers::pi / 180.0;
    const tyre::TyreForces free = m->evaluate({0.0, 0.0, w, 1.0});
    ASSERT_EQ(free.status, tyre::SolveStatus::ok) << f;
    ASSERT_TRUE(free.tyre_deflection_m && free.contact_length_m) << f;
    EXPECT_NEAR(*free.tyre_deflection_m, t.deflection_m, 0.10 * t.deflection_m) << f;
    EXPECT_NEAR(*free.contact_length_m, t.contact_length_m, 0.15 * t.contact_length_m) << f;
    const double c_alpha = (*m->evaluate({0.0, da, w, 1.0}).fy_N - *m->evaluate({0.0, -da, w, 1.0}).fy_N) / (2.0 * da);
    const double expected = t.lateral_stiffness_N_per_m3 * t.contact_width_m * t.contact_length_m * t.contact_length_m / 2.0;
    EXPECT_NEAR(c_alpha, expected, 0.25 * expected) << f;
    // The shipped numbers are the calibration rule's (K1 for the deflection, K5 for C'y b l^2/2),
    // rounded to three figures: 1 % catches a set that drifted from its rule.
    EXPECT_NEAR(*free.tyre_deflection_m, t.deflection_m, 0.01 * t.deflection_m) << f;
    EXPECT_NEAR(c_alpha, expected, 0.01 * expected) << f;
  }
}

// Every model, every shipped soil, s in [-0.9, 0.95], alpha in [0, 45 deg], W in [1, 15] kN: finite
// outputs, and either a converged solution that carries the load within 0.5 % or a reported
// failure of the one kind that is physics, not numerics: the spoke models' `no_bracket` when the
// soil cannot carry the load before the wheel has sunk to its entry-angle limit (80 deg, the rut
// nearly at the hub; docs/models.md). A `not_converged` anywhere is a defect.
TEST(ShippedFiles, EveryModelIsFiniteOnEveryShippedSoil) {
  const double deg = std::numbers::pi / 180.0;
  const tyre::TyreSpec spec = scenarios::load_tyre("7.50x18-table-4.1");
  // Soils firm enough for the 7.50 x 18 tyre to carry 15 kN above its hub: every point must converge.
  const std::set<std::string> must_carry_all = {"sandy-loam-table-4.1", "dry-sand-lll", "sandy-loam-15-lll",
                                                "lete-sand", "heavy-clay-25-wes", "concrete-dry", "asphalt-wet"};
  for (const auto& entry : scenarios::list_catalog("soil")) {
    const tyre::Soil soil = scenarios::load_soil(entry.path);
    for (const tyre::ModelInfo& info : tyre::registered_models()) {
      const bool spoke_family = info.name == "spoke" || info.name == "simple";
      const auto model = info.make(spec, soil);
      for (double s : {-0.9, -0.5, -0.1, 0.0, 0.05, 0.3, 0.7, 0.95}) {
        for (double a : {0.0, 2.0, 10.0, 25.0, 45.0}) {
          for (double w : {1e3, 3e3, 5.2e3, 15e3}) {
            const tyre::TyreForces f = model->evaluate({s, a * deg, w, 1.0});
            std::ostringstream where_text;
            where_text << info.name << " on " << entry.name << " s=" << s << " alpha=" << a << " W=" << w
                       << " status=" << tyre::to_string(f.status);
            const std::string where = where_text.str();
            for (const auto& q : {f.fx_N, f.fy_N, f.fz_N, f.mz_Nm, f.rolling_resistance_N, f.sinkage_m, f.contact_length_m}) {
              if (q) {
                ASSERT_TRUE(std::isfinite(*q)) << where;
              }
            }
            ASSERT_TRUE(f.fz_N.has_value()) << where;
            if (f.status == tyre::SolveStatus::ok) {
              ASSERT_NEAR(*f.fz_N, w, 0.005 * w) << where;  // vertical sum within 0.5 % of the load
              continue;
            }
            ASSERT_TRUE(spoke_family && f.status == tyre::SolveStatus::no_bracket) << where;
            ASSERT_FALSE(must_carry_all.count(entry.name)) << where;
          }
        }
      }
    }
  }
}
