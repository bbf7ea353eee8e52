// The soil's memory of the loads it has carried (Wong's repetitive normal loading; docs/models.md,
// "Soil that remembers"). A patch of soil first loaded follows the pressure-sinkage law of eq. 3.2
// from the original surface. Unloaded from its deepest point (z_u, p_u) it springs back along a
// line of stiffness k_u = k_0 + A_u z_u, and leaves a rut of depth z_r = z_u - p_u / k_u; reloaded,
// it climbs the same line back to (z_u, p_u) and beyond it follows eq. 3.2 again. Sinkage is
// measured from the original surface throughout.
//
// A tyre strip of width b may lie partly on soil with a history and partly on virgin soil (a rear
// tyre wider than the front tyre's rut): `weight` is the share of the width with the history, and
// the strip's pressure is the width-weighted mean of the two laws.
#pragma once

#include <array>

#include "tyre/soil.h"

namespace offroad::tyre {

// The deepest history a patch may be given from outside (`offroad tyre --history`, the C
// interface): a terrain's cells keep fp32, no tyre sinks 2 m, and 100 MPa is beyond any soil's bearing.
inline constexpr double kMaxHistoryDepth_m = 2.0;
inline constexpr double kMaxHistoryPressure_Pa = 1e8;

// What a patch of soil remembers.
struct LoadHistory {
  double deepest_m = 0.0;    // z_u: the largest sinkage reached, below the original surface
  double pressure_Pa = 0.0;  // p_u: the pressure carried there (the pre-consolidation pressure)
  bool virgin() const { return !(deepest_m > 0.0); }
};

// k_u = k_0 + A_u z_u, Wong's unloading-reloading stiffness, Pa/m.
double reload_stiffness_Pa_per_m(const Soil& soil, double deepest_m);

// The rut a history leaves once unloaded, z_r = z_u - p_u / k_u (>= 0).
double rut_depth_m(const Soil& soil, const LoadHistory& history);

// The pressure p_u soil keeps when a strip of width b loads it past its deepest point z_old (where
// it carried p_old) on down to sinkage z: along eq. 3.2 from there, p_old + k (z^n - z_old^n) with
// k = K_c / b + K_phi. Continuing from p_old keeps a history interpolated between cells continuous;
// on virgin soil (z_old = 0) it is eq. 3.2's k z^n. For z > z_old.
double pressure_loaded_on(const Soil& soil, double width_m, const LoadHistory& before, double sinkage_m);

// The history a patch keeps after a strip of width b pressed it to sinkage z (from the original
// surface): deeper than its deepest point, it is loaded on (pressure_loaded_on); within its history
// the reload was elastic and it keeps what it had.
LoadHistory pressed_to(const Soil& soil, double width_m, const LoadHistory& before, double sinkage_m);

// The pressure-sinkage law of a strip of width b with a history over `weight` of its width.
struct PressureLaw {
  double modulus = 0.0;    // K_c / b + K_phi, eq. 3.2
  double exponent = 1.0;   // n, eq. 3.2
  double weight = 0.0;     // share of the width with the history, [0, 1]
  double deepest_m = 0.0;  // z_u
  double pressure_Pa = 0.0;     // p_u
  double stiffness = 0.0;  // k_u, Pa/m
  double rut_m = 0.0;      // z_r
  double deepest_pow = 0.0;  // z_u^n, once

  bool virgin() const { return !(weight > 0.0); }
  // The sinkage below which the strip carries nothing: 0 where any of it is virgin, else z_r.
  double floor_m() const { return weight < 1.0 ? 0.0 : rut_m; }
  double pressure(double z) const;  // p(z), z from the original surface
  double slope(double z) const;     // dp/dz
  // Both at once, with one power of z (the spoke model's Newton step needs both).
  void pressure_and_slope(double z, double& p, double& dp_dz) const;
};

// A history that leaves no rut (k_u z_u <= p_u) gives the fresh soil's law: it sprang back fully.
PressureLaw pressure_law(const Soil& soil, double width_m, double weight, const LoadHistory& history);

// The sinkage at which the law reaches pressure p (the law is non-decreasing; the lowest such z).
double sinkage_at_pressure(const PressureLaw& law, double pressure_Pa);

// Work per unit area of pressing the strip from its surface down to z: the integral of p dz, J/m^2.
double compaction_work_per_area(const PressureLaw& law, double sinkage_m);

// The soil's history along a wheel's track around its contact: rows across the tyre's width, one a
// cell along the direction of travel, from `first_m` ahead of the point below the wheel centre
// (negative: behind it). Filled by the vehicle from the terrain's soil state each step, read by the
// tyre models through OperatingPoint::history. Plain data: no allocation.
struct SoilProfile {
  static constexpr int kMaxRows = 96;
  int rows = 0;
  double first_m = 0.0;     // distance of row 0 ahead of the point below the wheel centre
  double spacing_m = 0.05;  // row spacing; > 0
  std::array<float, kMaxRows> weight{};     // share of the width with a history
  std::array<float, kMaxRows> deepest_m{};  // mean z_u over that share
  std::array<float, kMaxRows> pressure_Pa{};  // mean p_u over that share
  bool virgin = true;  // no row has a history: the models take their memoryless path
  // The rows lie along `direction` times the model's forward: -1 for a model read mirrored (a
  // wheel running backwards), so that "ahead" is where the wheel is going.
  double direction = 1.0;

  // The same history all along the patch over `weight` of the width (one row): `offroad tyre
  // --history` and the tests.
  static SoilProfile uniform(double weight, const LoadHistory& history);

  // The history at distance x ahead, interpolated linearly between rows (the end rows beyond).
  double at(double x_m, LoadHistory& history) const;  // returns the weight
};

}  // namespace offroad::tyre
