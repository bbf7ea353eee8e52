// The ground: its height and normal at any (x, y) of the world, and the soil there.
// Three shapes: flat, a plane of any slope and direction, and a heightfield (a grid of heights,
// from a grayscale PNG or a CSV file, interpolated bilinearly). The soils are tyre::Soil values
// held here and named by index; sim/soil_zones.h says which one lies where.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "sim/soil_zones.h"
#include "tyre/soil.h"

namespace offroad::sim {

struct GroundPoint {
  double height_m = 0.0;                       // z of the surface at (x, y)
  Eigen::Vector3d normal_world{0.0, 0.0, 1.0};  // unit, out of the ground
  int soil = 0;                                // index into Terrain::soils()
};

// A grid of heights. Row 0 is the northern edge (largest y), as an image is viewed, and column 0
// the western edge (smallest x). Outside the grid the edge heights continue.
struct Heightfield {
  int columns = 0;                   // nx >= 2
  int rows = 0;                      // ny >= 2
  double spacing_m = 1.0;            // grid spacing in x and y; > 0
  Eigen::Vector2d origin_m{0, 0};    // world (x, y) of the south-west corner (column 0, last row)
  std::vector<double> heights_m;     // rows * columns, row-major from row 0

  double at(int column, int row) const { return heights_m[static_cast<std::size_t>(row) * columns + column]; }
};

// Bounds of a heightfield file (docs/scenarios.md, "Limits"), checked before it is decoded.
inline constexpr int kMaxHeightfieldSide = 4096;                  // points along x or y
inline constexpr std::uintmax_t kMaxHeightfieldCsvBytes = 256u << 20;  // 256 MiB of CSV text

// Checks a heightfield file without decoding it: a PNG's header gives its size, a CSV file's size
// bounds its text. Throws std::runtime_error with the rule broken (no file name: the caller has the
// file's place).
void check_heightfield_file(const std::string& path);

// A grayscale PNG (8 or 16 bit): black is z_min, white z_max. Throws std::runtime_error naming the file.
Heightfield heightfield_from_png(const std::string& path, double spacing_m, double z_min_m, double z_max_m,
                                 Eigen::Vector2d origin_m = {0, 0});
// A CSV grid of heights in metres, one row of the grid per line, comma separated.
Heightfield heightfield_from_csv(const std::string& path, double spacing_m, Eigen::Vector2d origin_m = {0, 0});

class Terrain {
 public:
  enum class Shape { flat, plane, heightfield };

  // z = height everywhere.
  static Terrain flat(std::vector<tyre::Soil> soils, double height_m = 0.0);
  // A plane through (0, 0, 0) rising at `slope_rad` towards the azimuth `uphill_azimuth_rad`
  // (measured from world +x towards +y). slope in [0, pi/2).
  static Terrain plane(std::vector<tyre::Soil> soils, double slope_rad, double uphill_azimuth_rad);
  static Terrain heightfield(std::vector<tyre::Soil> soils, Heightfield field);

  GroundPoint query(double x, double y) const;

  Shape shape() const { return shape_; }
  const std::vector<tyre::Soil>& soils() const { return soils_; }
  SoilZones& zones() { return zones_; }
  const SoilZones& zones() const { return zones_; }

 private:
  Terrain(Shape shape, std::vector<tyre::Soil> soils);
  double height_and_gradient(double x, double y, double& dzdx, double& dzdy) const;

  Shape shape_;
  std::vector<tyre::Soil> soils_;
  SoilZones zones_;
  double flat_height_m_ = 0.0;
  double plane_dzdx_ = 0.0, plane_dzdy_ = 0.0;
  Heightfield field_;
};

}  // namespace offroad::sim
