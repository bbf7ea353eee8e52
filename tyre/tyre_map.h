// A tyre model tabulated once and interpolated, for callers that evaluate it far more often than a
// direct solve can afford (a vehicle calls each wheel's model every step). One map serves every
// model of tyre/; its error against the direct model is tested per model (tests/tyre/test_tyre_map.cpp,
// tests/vehicle/test_wheel_ground.cpp).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "tyre/tyre_model.h"

namespace offroad::tyre {

// A tyre model tabulated once over slip, |slip angle| and load, interpolated linearly (trilinear)
// in each. Nodes: slip s_k = sign(t) t^2 for t uniform in [-1, 1] (dense near free rolling),
// |alpha|_k = alpha_max (k/N)^2, load W_k = load_max (k/N)^2 (dense at light loads, where soil
// cohesion makes the forces rise steeply from zero); above load_max the forces scale with the load. Fy and Mz are taken odd in alpha, the rest even (true of every model of tyre/;
// a test checks it). Undefined quantities of the model stay undefined.
struct TyreMapGrid {
  int slips = 41;            // >= 5, odd so that s = 0 is a node
  int slip_angles = 25;      // >= 3
  int loads = 13;            // >= 2
  double slip_angle_max_rad = 1.5533430342749532;  // 89 deg
  double load_max_N = 40.0e3;  // > 0
};

class TyreMap final : public TyreModel {
 public:
  TyreMap(const TyreModel& model, const TyreMapGrid& grid);
  std::string_view name() const override { return name_; }
  TyreForces evaluate(const OperatingPoint& op, WarmStart* warm = nullptr) const override;

 private:
  static constexpr int kQuantities = 7;  // Fx, Fy, Mz, rolling resistance, sinkage, contact offset, axle torque
  double& at(int w, int a, int s, int q) { return table_[((static_cast<std::size_t>(w) * na_ + a) * ns_ + s) * kQuantities + q]; }
  double at(int w, int a, int s, int q) const { return table_[((static_cast<std::size_t>(w) * na_ + a) * ns_ + s) * kQuantities + q]; }

  std::string name_;
  TyreMapGrid grid_;
  int ns_, na_, nw_;
  std::vector<double> slip_nodes_, angle_nodes_, load_nodes_;
  std::array<bool, kQuantities> defined_{};
  std::vector<double> table_;
};

}  // namespace offroad::tyre
