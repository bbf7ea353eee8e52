// Courses drawn with cones: the ISO 3888-1 double lane change, and the cones of a scenario file.
#pragma once

#include "scenarios/spec/scenario.h"

namespace offroad::scenarios {

// ISO 3888-1 (facts.md section 4), for a vehicle of width b: section 1, 15 m, lane 1.1 b + 0.25 m;
// a 30 m gap; section 2, 25 m, lane 1.2 b + 0.25 m, shifted sideways by `offset_m` (to the left);
// a 25 m gap; section 3, 15 m, lane 1.3 b + 0.25 m, back on the original line. Fills the cones
// (both edges of each lane, about every 4-6 m) and a centreline through the lanes joined by
// half-cosine transitions across the gaps, which the path driver follows.
void build_iso3888_1(CourseSpec& course);

// A circle of radius |radius_m| entered at (start_x, start_y) heading +x, turning left for a positive
// radius and right for a negative one (ISO 4138 constant radius), with a 30 m straight run-in.
void build_circle(CourseSpec& course);

// A cone counts as hit when a tyre's contact passes within half the tyre's width plus the cone's
// base radius of it.
inline constexpr double kConeBaseRadiusM = 0.15;

}  // namespace offroad::scenarios
