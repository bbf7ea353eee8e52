// Terrain shapes: flat, plane of any slope and direction, heightfield from CSV and PNG.
#include "sim/terrain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>

#include "tests/support/shipped.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

using offroad::sim::Heightfield;
using offroad::sim::Terrain;

namespace {
constexpr double kTight = 1e-12;
// The shapes do not depend on the soil; any shipped one will do.
const std::vector<offroad::tyre::Soil> kSoils{offroad::test::table41_soil()};
}  // namespace

TEST(Terrain, PlaneRisesTowardsItsAzimuthWithTheRightNormal) {
  const double slope = 15.0 * std::numbers::pi / 180.0, azimuth = 0.5;
  const Terrain t = Terrain::plane(kSoils, slope, azimuth);
  const auto p = t.query(2.0 * std::cos(azimuth), 2.0 * std::sin(azimuth));
  EXPECT_NEAR(p.height_m, 2.0 * std::tan(slope), kTight);
  EXPECT_NEAR(std::acos(p.normal_world.z()), slope, kTight);
  // The normal leans away from the uphill direction.
  EXPECT_NEAR(p.normal_world.head<2>().normalized().dot(Eigen::Vector2d(-std::cos(azimuth), -std::sin(azimuth))), 1.0, kTight);
  // Across the slope the height does not change.
  EXPECT_NEAR(t.query(-std::sin(azimuth), std::cos(azimuth)).height_m, 0.0, kTight);
}

TEST(Terrain, CsvHeightfieldInterpolatesBilinearlyWithRowZeroNorth) {
  const std::string path = ::testing::TempDir() + "field.csv";
  {
    std::ofstream out(path);
    out << "1, 2\n0, 0\n";  // north row 1 2, south row 0 0
  }
  const Terrain t = Terrain::heightfield(kSoils, offroad::sim::heightfield_from_csv(path, 2.0));
  EXPECT_NEAR(t.query(0.0, 0.0).height_m, 0.0, kTight);   // south-west corner
  EXPECT_NEAR(t.query(0.0, 2.0).height_m, 1.0, kTight);   // north-west
  EXPECT_NEAR(t.query(2.0, 2.0).height_m, 2.0, kTight);   // north-east
  EXPECT_NEAR(t.query(1.0, 1.0).height_m, 0.75, kTight);  // centre: mean of the four
  // Gradient at the centre: dz/dx = (2 - 1)/2 * 1/2, dz/dy = (1.5 - 0)/2.
  const Eigen::Vector3d n = t.query(1.0, 1.0).normal_world;
  EXPECT_NEAR(-n.x() / n.z(), 0.25, kTight);
  EXPECT_NEAR(-n.y() / n.z(), 0.75, kTight);
  std::remove(path.c_str());
}

// A position gone non-finite has no height (NaN, for the run's numerical checks to report), and
// the query converts no NaN to a grid index.
TEST(Terrain, AHeightfieldAtANonFinitePointHasNoHeight) {
  const std::string path = ::testing::TempDir() + "nan-field.csv";
  {
    std::ofstream out(path);
    out << "1, 2\n0, 0\n";
  }
  const Terrain t = Terrain::heightfield(kSoils, offroad::sim::heightfield_from_csv(path, 2.0));
  EXPECT_TRUE(std::isnan(t.query(std::nan(""), 1.0).height_m));
  EXPECT_TRUE(std::isnan(t.query(1.0, std::numeric_limits<double>::infinity()).height_m));
  EXPECT_NEAR(t.query(1.0, 1.0).height_m, 0.75, kTight);  // a finite point as before
  std::remove(path.c_str());
}

TEST(Terrain, CsvWithRaggedRowsIsAnErrorNamingTheLine) {
  const std::string path = ::testing::TempDir() + "ragged.csv";
  {
    std::ofstream out(path);
    out << "1, 2\n0\n";
  }
  try {
    offroad::sim::heightfield_from_csv(path, 1.0);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ":2: error: row has 1 values, the first row has 2");
  }
  std::remove(path.c_str());
}

TEST(Terrain, PngHeightfieldMapsGreyLevelsToHeights) {
  const std::string path = ::testing::TempDir() + "field.png";
  const unsigned char pixels[4] = {0, 255, 51, 102};  // north row: 0 255; south row: 51 102
  ASSERT_NE(stbi_write_png(path.c_str(), 2, 2, 1, pixels, 2), 0);
  const Terrain t = Terrain::heightfield(kSoils, offroad::sim::heightfield_from_png(path, 1.0, -1.0, 4.0));
  EXPECT_NEAR(t.query(1.0, 1.0).height_m, 4.0, kTight);                 // north-east, white
  EXPECT_NEAR(t.query(0.0, 0.0).height_m, -1.0 + 5.0 * 51.0 / 255.0, kTight);  // south-west
  std::remove(path.c_str());
}

TEST(Terrain, SoilZonesNameTheSoilUnderAPoint) {
  Terrain t = Terrain::flat({offroad::test::table41_soil(), offroad::test::shipped_soil("concrete-dry")});
  t.zones().add_rectangle("road", 0.0, -2.0, 100.0, 2.0, 1);
  EXPECT_EQ(t.query(50.0, 0.0).soil, 1);
  EXPECT_EQ(t.query(50.0, 3.0).soil, 0);
}
