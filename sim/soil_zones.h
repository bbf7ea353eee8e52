// Which soil lies where: rectangles and polygons in the ground plane (world x, y), each naming a
// soil by its index in the terrain's soil list; the default soil everywhere else. Where zones
// overlap, the one added last wins, so a patch can be laid over a field.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace offroad::sim {

struct SoilZone {
  std::string name;                      // for messages and outputs
  std::vector<Eigen::Vector2d> polygon;  // vertices in order (either sense), >= 3, not self-intersecting
  int soil = 0;                          // index into the terrain's soils; >= 0
  Eigen::Vector2d box_min, box_max;      // bounding box, filled by add()
};

class SoilZones {
 public:
  explicit SoilZones(int default_soil = 0) : default_soil_(default_soil) {}

  // Throws std::invalid_argument for fewer than 3 vertices, a negative soil index or a zero area.
  void add_polygon(std::string name, std::vector<Eigen::Vector2d> polygon, int soil);
  // An axis-aligned rectangle [x0, x1] x [y0, y1] (x0 < x1, y0 < y1).
  void add_rectangle(std::string name, double x0, double y0, double x1, double y1, int soil);

  int soil_at(double x, double y) const;
  int default_soil() const { return default_soil_; }
  const std::vector<SoilZone>& zones() const { return zones_; }

 private:
  int default_soil_;
  std::vector<SoilZone> zones_;
};

// Even-odd point-in-polygon test; points on an edge may fall either way.
bool polygon_contains(const std::vector<Eigen::Vector2d>& polygon, double x, double y);

}  // namespace offroad::sim
