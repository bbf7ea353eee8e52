// Soil zones: rectangles and polygons, the last added wins, the default soil elsewhere.
#include "sim/soil_zones.h"

#include <gtest/gtest.h>

using offroad::sim::SoilZones;

TEST(SoilZones, PolygonsAndRectanglesWithTheLastOneOnTop) {
  SoilZones z(0);
  z.add_rectangle("field", -10, -10, 10, 10, 1);
  z.add_polygon("wet patch", {{0, 0}, {4, 0}, {0, 4}}, 2);  // a triangle
  EXPECT_EQ(z.soil_at(20, 0), 0);
  EXPECT_EQ(z.soil_at(-5, -5), 1);
  EXPECT_EQ(z.soil_at(1, 1), 2);
  EXPECT_EQ(z.soil_at(3, 3), 1);  // outside the triangle's hypotenuse
}

TEST(SoilZones, ConcavePolygon) {
  SoilZones z(0);
  // An L shape.
  z.add_polygon("L", {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}, 1);
  EXPECT_EQ(z.soil_at(0.5, 2.5), 1);
  EXPECT_EQ(z.soil_at(2.0, 2.0), 0);
  EXPECT_EQ(z.soil_at(2.5, 0.5), 1);
}

TEST(SoilZones, BadZonesAreRejected) {
  SoilZones z;
  EXPECT_THROW(z.add_polygon("line", {{0, 0}, {1, 1}}, 0), std::invalid_argument);
  EXPECT_THROW(z.add_polygon("flat", {{0, 0}, {1, 1}, {2, 2}}, 0), std::invalid_argument);
  EXPECT_THROW(z.add_rectangle("neg", 0, 0, 1, 1, -1), std::invalid_argument);
}
