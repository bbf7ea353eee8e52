#include "tyre/tyre_map.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace offroad::tyre {

TyreMap::TyreMap(const TyreModel& model, const TyreMapGrid& grid)
    : name_(std::string(model.name()) + " (map)"), grid_(grid), ns_(grid.slips), na_(grid.slip_angles), nw_(grid.loads) {
  if (ns_ < 5 || ns_ % 2 == 0 || na_ < 3 || nw_ < 2 || !(grid.load_max_N > 0.0) ||
      !(grid.slip_angle_max_rad > 0.0 && grid.slip_angle_max_rad < 1.5707963267948966))
    throw std::invalid_argument("TyreMap: grid out of range");
  slip_nodes_.resize(static_cast<std::size_t>(ns_));
  for (int i = 0; i < ns_; ++i) {
    const double t = -1.0 + 2.0 * i / (ns_ - 1.0);
    slip_nodes_[i] = (t < 0.0 ? -1.0 : 1.0) * t * t;
  }
  slip_nodes_[(ns_ - 1) / 2] = 0.0;
  angle_nodes_.resize(static_cast<std::size_t>(na_));
  for (int j = 0; j < na_; ++j) {
    const double r = j / (na_ - 1.0);
    angle_nodes_[j] = grid.slip_angle_max_rad * r * r;
  }
  load_nodes_.resize(static_cast<std::size_t>(nw_));
  for (int k = 0; k < nw_; ++k) {
    const double r = k / (nw_ - 1.0);
    load_nodes_[k] = grid.load_max_N * r * r;
  }
  table_.assign(static_cast<std::size_t>(nw_) * na_ * ns_ * kQuantities, 0.0);
  const TyreForces probe = model.evaluate(OperatingPoint{0.1, 0.1, 0.5 * grid.load_max_N, 1.0});
  defined_ = {probe.fx_N.has_value(),       probe.fy_N.has_value(), probe.mz_Nm.has_value(),
              probe.rolling_resistance_N.has_value(), probe.sinkage_m.has_value(), probe.contact_offset_m.has_value(),
              probe.axle_torque_Nm.has_value()};
  for (int w = 1; w < nw_; ++w) {  // node 0 is W = 0: no forces
    for (int a = 0; a < na_; ++a) {
      WarmStart warm;
      for (int s = 0; s < ns_; ++s) {
        const TyreForces f =
            model.evaluate(OperatingPoint{slip_nodes_[s], angle_nodes_[a], load_nodes_[w], 1.0}, &warm);
        const double q[kQuantities] = {f.fx_N.value_or(0.0),      f.fy_N.value_or(0.0),
                                       f.mz_Nm.value_or(0.0),     f.rolling_resistance_N.value_or(0.0),
                                       f.sinkage_m.value_or(0.0), f.contact_offset_m.value_or(0.0),
                                       f.axle_torque_Nm.value_or(0.0)};
        for (int k = 0; k < kQuantities; ++k) {
          if (!std::isfinite(q[k]))
            throw std::runtime_error("TyreMap: model '" + std::string(model.name()) + "' gives a non-finite value at a node");
          at(w, a, s, k) = q[k];
        }
      }
    }
  }
}

TyreForces TyreMap::evaluate(const OperatingPoint& op, WarmStart*) const {
  // A non-finite operating point gives non-finite forces, for the caller's numerical checks to
  // report where and when (and no float-to-int conversion of a NaN below, which is undefined).
  if (!std::isfinite(op.slip) || !std::isfinite(op.slip_angle_rad) || !std::isfinite(op.load_N)) {
    TyreForces bad;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    bad.fx_N = bad.fy_N = bad.fz_N = bad.mz_Nm = nan;
    bad.status = SolveStatus::not_converged;
    return bad;
  }
  assert(op.load_N >= 0.0);
  const double s = std::clamp(op.slip, -1.0, 1.0);
  const double t = (s < 0.0 ? -1.0 : 1.0) * std::sqrt(std::abs(s));
  const int i = std::clamp(static_cast<int>((t + 1.0) * 0.5 * (ns_ - 1)), 0, ns_ - 2);
  const double fs = (s - slip_nodes_[i]) / (slip_nodes_[i + 1] - slip_nodes_[i]);

  const double alpha = std::min(std::abs(op.slip_angle_rad), grid_.slip_angle_max_rad);
  const int j = std::clamp(static_cast<int>(std::sqrt(alpha / grid_.slip_angle_max_rad) * (na_ - 1)), 0, na_ - 2);
  const double fa = (alpha - angle_nodes_[j]) / (angle_nodes_[j + 1] - angle_nodes_[j]);

  double scale = 1.0;
  double load = op.load_N;
  if (load > grid_.load_max_N) {
    scale = load / grid_.load_max_N;  // beyond the map: forces taken proportional to load
    load = grid_.load_max_N;
  }
  const int k = std::clamp(static_cast<int>(std::sqrt(load / grid_.load_max_N) * (nw_ - 1)), 0, nw_ - 2);
  const double fw = (load - load_nodes_[k]) / (load_nodes_[k + 1] - load_nodes_[k]);

  double q[kQuantities] = {};
  const double ws[2] = {1.0 - fw, fw};
  const double as[2] = {1.0 - fa, fa};
  const double ss[2] = {1.0 - fs, fs};
  for (int dw = 0; dw < 2; ++dw)
    for (int da = 0; da < 2; ++da)
      for (int ds = 0; ds < 2; ++ds) {
        const double weight = ws[dw] * as[da] * ss[ds];
        const double* node = &table_[((static_cast<std::size_t>(k + dw) * na_ + j + da) * ns_ + i + ds) * kQuantities];
        for (int n = 0; n < kQuantities; ++n) q[n] += weight * node[n];
      }
  const double side = op.slip_angle_rad < 0.0 ? -1.0 : 1.0;
  TyreForces out;
  out.fz_N = op.load_N;
  if (defined_[0]) out.fx_N = scale * q[0];
  if (defined_[1]) out.fy_N = side * scale * q[1];
  if (defined_[2]) out.mz_Nm = side * scale * q[2];
  if (defined_[3]) out.rolling_resistance_N = scale * q[3];
  if (defined_[4]) out.sinkage_m = q[4];
  if (defined_[5]) out.contact_offset_m = q[5];
  if (defined_[6]) out.axle_torque_Nm = scale * q[6];
  return out;
}

}  // namespace offroad::tyre
