#include "vehicle/soil_memory.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

namespace offroad::vehicle {

void read_soil_history(const sim::SoilState& state, const WheelTrack& w, double direction, const sim::SoilTile*& hint,
                       tyre::SoilProfile& h) {
  h.virgin = true;
  h.rows = 0;
  if (state.tiles_made() == 0) return;
  const double a = state.cell_size_m();
  // The patch reaches at most 0.7 R ahead of the wheel centre (an entry angle of 44 deg); behind
  // the deepest point the spoke models' tips ride on the compacted surface and read no history.
  const double reach = kReadReachRadii * w.radius_m;
  const double lo = direction > 0.0 ? -a : -reach;
  const double hi = direction > 0.0 ? reach : a;
  const double spacing = std::max(a, (hi - lo) / (tyre::SoilProfile::kMaxRows - 1));
  h.rows = std::min(tyre::SoilProfile::kMaxRows, static_cast<int>((hi - lo) / spacing) + 1);
  h.first_m = lo;
  h.spacing_m = spacing;
  const Eigen::Vector2d fwd = w.forward;
  const Eigen::Vector2d left(-fwd.y(), fwd.x());
  const Eigen::Vector2d below = w.below_centre;
  const double b = w.width_m;
  const int across = std::max(1, static_cast<int>(std::ceil(b / a)));
  // No tile under the patch's box: fresh soil, without a cell's lookup.
  {
    const Eigen::Vector2d p0 = below + lo * fwd, p1 = below + hi * fwd;
    const double pad = 0.5 * b + a;
    const Eigen::Vector2d box_lo = p0.cwiseMin(p1).array() - pad, box_hi = p0.cwiseMax(p1).array() + pad;
    if (!state.any_tile(state.cell_index(box_lo.x()), state.cell_index(box_lo.y()), state.cell_index(box_hi.x()),
                        state.cell_index(box_hi.y()))) {
      h.rows = 0;
      return;
    }
  }
  // Each sample point interpolates the cells around it bilinearly (between cell centres), so that
  // the history a wheel reads moves continuously with the wheel: a cell counted whole or not at
  // all would make the law along the patch, and the model's answer, jump as the wheel drifts
  // sideways across the cells.
  for (int r = 0; r < h.rows; ++r) {
    const Eigen::Vector2d centre = below + (lo + r * spacing) * fwd;
    double share = 0.0, deepest = 0.0, pressure = 0.0;
    for (int k = 0; k < across; ++k) {
      const Eigen::Vector2d q = centre + ((k + 0.5) / across - 0.5) * b * left;
      const double fx = q.x() / a - 0.5, fy = q.y() / a - 0.5;
      const long i0 = static_cast<long>(std::floor(fx)), j0 = static_cast<long>(std::floor(fy));
      const double tx = fx - i0, ty = fy - j0;
      for (int corner = 0; corner < 4; ++corner) {
        const int di = corner & 1, dj = corner >> 1;
        // A cell that kept no rut sprang back fully and reloads as fresh soil (pressure_law).
        const sim::SoilCell* c = state.find(i0 + di, j0 + dj, hint);
        if (c == nullptr || !(c->rut_m > 0.0f)) continue;
        const double f = (di ? tx : 1.0 - tx) * (dj ? ty : 1.0 - ty);
        share += f;
        deepest += f * c->deepest_m;
        pressure += f * c->pressure_Pa;
      }
    }
    h.weight[r] = static_cast<float>(share / across);
    h.deepest_m[r] = share > 0.0 ? static_cast<float>(deepest / share) : 0.0f;
    h.pressure_Pa[r] = share > 0.0 ? static_cast<float>(pressure / share) : 0.0f;
    if (share > 0.0) h.virgin = false;
  }
}

namespace {
// A wheel that has turned by more than a degree since it read the history reads it again.
constexpr double kReadTurnCosine = 0.99984769515639127;  // cos(1 deg)
}  // namespace

const tyre::SoilProfile& SoilHistoryReader::update(const sim::SoilState& state, const WheelTrack& w, double direction) {
  const double a = state.cell_size_m();
  const Eigen::Vector2d moved = w.below_centre - at_;
  const double along = moved.dot(forward_);
  const double sideways = std::abs(moved.dot(Eigen::Vector2d(-forward_.y(), forward_.x())));
  const bool stale = !valid_ || std::abs(along) > 0.5 * a || sideways > 0.25 * a || w.forward.dot(forward_) < kReadTurnCosine ||
                     direction != direction_;
  if (!stale) {
    profile_.first_m = first_m_ - along;  // rows along the heading, fixed on the ground
    return profile_;
  }
  read_soil_history(state, w, direction, hint_, profile_);
  valid_ = true;
  at_ = w.below_centre;
  forward_ = w.forward;
  direction_ = direction;
  first_m_ = profile_.first_m;
  return profile_;
}

double write_soil_history(sim::SoilState& state, const WheelTrack& w, double direction, const tyre::Soil& soil, double z,
                          SoilWriteCursor& cursor) {
  // Cells are written as they leave the patch's deformable front, a lag behind the point below
  // the centre, so that the wheel never reads its own rut: behind its deepest point the spoke
  // models' tips ride on the compacted surface and read no history, and a cell written under the
  // front would be read back as history by the same pass.
  const double lag = std::max(kWriteLagRadii * w.radius_m, 3.0 * state.cell_size_m());
  const Eigen::Vector2d here = w.below_centre - direction * lag * w.forward;
  if (!(z > 0.0) || !std::isfinite(z)) {
    cursor.has_last = false;
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double a = state.cell_size_m(), b = w.width_m;
  // The path since the last write; a jump of more than a metre (a restart) is not swept.
  Eigen::Vector2d from = cursor.has_last ? cursor.last : here;
  if ((here - from).norm() > 1.0) from = here;
  const Eigen::Vector2d seg = here - from;
  const double length = seg.norm();
  const Eigen::Vector2d along = length > 1e-9 ? Eigen::Vector2d(seg / length)
                                              : w.forward;
  const Eigen::Vector2d left(-along.y(), along.x());
  const double ext = 0.5 * a, half = 0.5 * b;
  Eigen::Vector2d lo = from, hi = from;
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(from - ext * along + half * left), Eigen::Vector2d(from - ext * along - half * left),
                                        Eigen::Vector2d(here + ext * along + half * left), Eigen::Vector2d(here + ext * along - half * left)}) {
    lo = lo.cwiseMin(corner);
    hi = hi.cwiseMax(corner);
  }
  const float zf = static_cast<float>(z);
  for (long j = state.cell_index(lo.y()); j <= state.cell_index(hi.y()); ++j) {
    for (long i = state.cell_index(lo.x()); i <= state.cell_index(hi.x()); ++i) {
      const Eigen::Vector2d c(state.cell_centre(i), state.cell_centre(j));
      const double s = (c - from).dot(along), side = (c - from).dot(left);
      if (s < -ext || s > length + ext || std::abs(side) > half) continue;
      const sim::SoilCell* old = state.find(i, j, cursor.read_hint);
      if (old != nullptr && !(zf > old->deepest_m)) continue;  // reloaded within its history: elastic
      // Loaded past its deepest point: along eq. 3.2 from there (tyre::pressure_loaded_on).
      const tyre::LoadHistory before = old ? tyre::LoadHistory{old->deepest_m, old->pressure_Pa} : tyre::LoadHistory{};
      const double p_new = tyre::pressure_loaded_on(soil, b, before, z);
      sim::SoilCell& cell = state.write(i, j, cursor.write_hint);
      cell.deepest_m = zf;
      cell.pressure_Pa = static_cast<float>(p_new);
      cell.rut_m = static_cast<float>(tyre::rut_depth_m(soil, tyre::LoadHistory{z, p_new}));
    }
  }
  cursor.last = here;
  cursor.has_last = true;
  const sim::SoilCell* behind = state.find(state.cell_index(here.x()), state.cell_index(here.y()), cursor.read_hint);
  return behind ? behind->rut_m : 0.0;
}

}  // namespace offroad::vehicle
