#include "vehicle/drawbar.h"

#include <algorithm>
#include <cmath>

namespace offroad::vehicle {

double draft_N(const DrawbarSpec& s, double v) {
  v = std::abs(v);
  switch (s.kind) {
    case DrawbarKind::none: return 0.0;
    case DrawbarKind::constant: return s.pull_N;
    case DrawbarKind::speed_dependent: return s.f0_N + s.f1_N_s_per_m * v + s.f2_N_s2_per_m2 * v * v;
    case DrawbarKind::asabe_d497:
      return s.texture_factor * (s.a_N_per_m2 + s.b_N_s_per_m3 * v + s.c_N_s2_per_m4 * v * v) * s.width_m * s.depth_m;
  }
  return 0.0;
}

double drawbar_force_N(const DrawbarSpec& s, double v) {
  return -draft_N(s, v) * std::clamp(v / s.hold_speed_mps, -1.0, 1.0);
}

}  // namespace offroad::vehicle
