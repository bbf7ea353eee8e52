#include "scenarios/spec/course.h"

#include <cmath>
#include <numbers>

namespace offroad::scenarios {

void build_iso3888_1(CourseSpec& c) {
  const double b = c.vehicle_width_m;
  const double x0 = c.start_x_m, y0 = c.start_y_m;
  struct Section {
    double x_start, length, width, centre_y;
  };
  const Section sections[3] = {{x0, 15.0, 1.1 * b + 0.25, y0},
                               {x0 + 45.0, 25.0, 1.2 * b + 0.25, y0 + c.offset_m},
                               {x0 + 95.0, 15.0, 1.3 * b + 0.25, y0}};
  c.cones.clear();
  for (const Section& s : sections) {
    const int gaps = static_cast<int>(std::ceil(s.length / 6.0));  // cones at most 6 m apart
    for (int i = 0; i <= gaps; ++i) {
      const double x = s.x_start + s.length * i / gaps;
      c.cones.push_back({{x, s.centre_y + 0.5 * s.width}});
      c.cones.push_back({{x, s.centre_y - 0.5 * s.width}});
    }
  }
  // Centreline: straight through each lane, half-cosine across each gap, long run-in and run-out.
  c.centreline.clear();
  c.centreline.push_back({x0 - 60.0, y0});
  auto straight = [&](const Section& s) {
    for (double x = s.x_start; x <= s.x_start + s.length + 1e-9; x += 1.0) c.centreline.push_back({x, s.centre_y});
  };
  auto transition = [&](const Section& from, const Section& to) {
    const double xa = from.x_start + from.length, xb = to.x_start;
    for (double x = xa + 1.0; x < xb - 1e-9; x += 1.0) {
      const double f = 0.5 - 0.5 * std::cos(std::numbers::pi * (x - xa) / (xb - xa));
      c.centreline.push_back({x, from.centre_y + f * (to.centre_y - from.centre_y)});
    }
  };
  straight(sections[0]);
  transition(sections[0], sections[1]);
  straight(sections[1]);
  transition(sections[1], sections[2]);
  straight(sections[2]);
  c.centreline.push_back({x0 + 200.0, y0});
}

void build_circle(CourseSpec& c) {
  const double r = std::abs(c.radius_m), side = c.radius_m >= 0.0 ? 1.0 : -1.0;
  const Eigen::Vector2d start(c.start_x_m, c.start_y_m), centre = start + Eigen::Vector2d(0.0, side * r);
  c.centreline.clear();
  c.centreline.push_back(start - Eigen::Vector2d(30.0, 0.0));
  // About 1 m chords: the chord error r (1 - cos(0.5/r)) stays under 1 cm for r >= 12.5 m.
  const int per_lap = std::max(36, static_cast<int>(std::ceil(2.0 * std::numbers::pi * r)));
  for (int i = 0; i <= per_lap * c.laps; ++i) {
    const double a = 2.0 * std::numbers::pi * i / per_lap;
    c.centreline.push_back(centre + Eigen::Vector2d(r * std::sin(a), -side * r * std::cos(a)));
  }
}

}  // namespace offroad::scenarios
