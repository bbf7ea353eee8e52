#include "sim/soil_zones.h"

#include <cmath>
#include <stdexcept>

namespace offroad::sim {

bool polygon_contains(const std::vector<Eigen::Vector2d>& p, double x, double y) {
  bool inside = false;
  const std::size_t n = p.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = p[i];
    const Eigen::Vector2d& b = p[j];
    // Does the edge a-b cross the horizontal ray from (x, y) towards +x?
    if ((a.y() > y) != (b.y() > y)) {
      const double x_cross = a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (x < x_cross) inside = !inside;
    }
  }
  return inside;
}

void SoilZones::add_polygon(std::string name, std::vector<Eigen::Vector2d> polygon, int soil) {
  if (polygon.size() < 3) throw std::invalid_argument("soil zone '" + name + "': a polygon needs at least 3 vertices");
  if (soil < 0) throw std::invalid_argument("soil zone '" + name + "': soil index must be >= 0");
  double twice_area = 0.0;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
    twice_area += polygon[j].x() * polygon[i].y() - polygon[i].x() * polygon[j].y();
  if (!(std::abs(twice_area) > 0.0)) throw std::invalid_argument("soil zone '" + name + "': polygon has zero area");
  SoilZone z;
  z.name = std::move(name);
  z.soil = soil;
  z.box_min = z.box_max = polygon.front();
  for (const Eigen::Vector2d& v : polygon) {
    z.box_min = z.box_min.cwiseMin(v);
    z.box_max = z.box_max.cwiseMax(v);
  }
  z.polygon = std::move(polygon);
  zones_.push_back(std::move(z));
}

void SoilZones::add_rectangle(std::string name, double x0, double y0, double x1, double y1, int soil) {
  if (!(x0 < x1 && y0 < y1)) throw std::invalid_argument("soil zone '" + name + "': rectangle needs x0 < x1 and y0 < y1");
  add_polygon(std::move(name), {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, soil);
}

int SoilZones::soil_at(double x, double y) const {
  for (auto it = zones_.rbegin(); it != zones_.rend(); ++it) {
    if (x < it->box_min.x() || x > it->box_max.x() || y < it->box_min.y() || y > it->box_max.y()) continue;
    if (polygon_contains(it->polygon, x, y)) return it->soil;
  }
  return default_soil_;
}

}  // namespace offroad::sim
