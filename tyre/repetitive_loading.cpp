#include "tyre/repetitive_loading.h"

#include <algorithm>
#include <cmath>

namespace offroad::tyre {

double reload_stiffness_Pa_per_m(const Soil& soil, double deepest_m) {
  return soil.unloading_modulus + soil.unloading_modulus_slope * deepest_m;  // k_u = k_0 + A_u z_u (Wong)
}

double rut_depth_m(const Soil& soil, const LoadHistory& h) {
  if (h.virgin()) return 0.0;
  const double k_u = reload_stiffness_Pa_per_m(soil, h.deepest_m);
  return k_u > 0.0 ? std::max(h.deepest_m - h.pressure_Pa / k_u, 0.0) : 0.0;  // z_r = z_u - p_u / k_u
}

double pressure_loaded_on(const Soil& soil, double width_m, const LoadHistory& before, double sinkage_m) {
  const double modulus = soil.cohesive_modulus / width_m + soil.frictional_modulus;  // eq. 3.2
  const double n = soil.sinkage_exponent;
  const double z_old = before.deepest_m;
  return before.pressure_Pa + modulus * (std::pow(sinkage_m, n) - (z_old > 0.0 ? std::pow(z_old, n) : 0.0));
}

LoadHistory pressed_to(const Soil& soil, double width_m, const LoadHistory& before, double sinkage_m) {
  if (!(sinkage_m > before.deepest_m)) return before;  // reloaded within its history: elastic
  return LoadHistory{sinkage_m, pressure_loaded_on(soil, width_m, before, sinkage_m)};
}

PressureLaw pressure_law(const Soil& soil, double width_m, double weight, const LoadHistory& h) {
  PressureLaw law;
  law.modulus = soil.cohesive_modulus / width_m + soil.frictional_modulus;  // eq. 3.2
  law.exponent = soil.sinkage_exponent;
  if (h.virgin() || !(weight > 0.0)) return law;
  // An unloading line softer than the secant through the origin (k_u z_u < p_u: shallow sinkage,
  // k_u falling to k_0 with z_u) would lift the surface above the original: the soil springs back
  // fully, no rut, and reloads along eq. 3.2 as fresh soil does (a softer secant would make a
  // reloaded soil give way more easily than a fresh one).
  const double rut = rut_depth_m(soil, h);
  if (!(rut > 0.0)) return law;
  law.weight = std::min(weight, 1.0);
  law.deepest_m = h.deepest_m;
  law.pressure_Pa = std::max(h.pressure_Pa, 0.0);
  law.stiffness = reload_stiffness_Pa_per_m(soil, h.deepest_m);
  law.rut_m = rut;
  law.deepest_pow = std::pow(law.deepest_m, law.exponent);
  return law;
}

double PressureLaw::pressure(double z) const {
  double p, dp;
  pressure_and_slope(z, p, dp);
  return p;
}

double PressureLaw::slope(double z) const {
  double p, dp;
  pressure_and_slope(z, p, dp);
  return dp;
}

void PressureLaw::pressure_and_slope(double z, double& p, double& dp) const {
  if (!(z > 0.0)) {
    p = dp = 0.0;
    return;
  }
  const double zn = std::pow(z, exponent);
  const double v = modulus * zn, dv = exponent * v / z;  // eq. 3.2 and its slope
  if (virgin()) {
    p = v;
    dp = dv;
    return;
  }
  // The history's own law: nothing above the rut, the reloading line up to the deepest point, then
  // eq. 3.2 again, continued from p_u (eq. 3.2 itself for a history that eq. 3.2 made; continuous
  // for one interpolated between cells).
  double h = 0.0, dh = 0.0;
  if (z > deepest_m) {
    h = pressure_Pa + modulus * (zn - deepest_pow);
    dh = dv;
  } else if (z > rut_m) {
    h = stiffness * (z - rut_m);
    dh = stiffness;
  }
  p = (1.0 - weight) * v + weight * h;
  dp = (1.0 - weight) * dv + weight * dh;
}

double sinkage_at_pressure(const PressureLaw& l, double p) {
  if (!(p > 0.0)) return l.floor_m();
  const double n = l.exponent;
  if (l.virgin()) return std::pow(p / l.modulus, 1.0 / n);  // eq. 3.2 inverted
  if (l.weight >= 1.0) {
    if (p <= l.pressure_Pa) return l.rut_m + p / l.stiffness;
    return std::pow((p - l.pressure_Pa) / l.modulus + l.deepest_pow, 1.0 / n);
  }
  // Mixed: the virgin share alone bounds the sinkage from above; bisection on the monotone law.
  double lo = 0.0, hi = std::pow(p / ((1.0 - l.weight) * l.modulus), 1.0 / n);
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (l.pressure(mid) < p ? lo : hi) = mid;
  }
  return hi;
}

double compaction_work_per_area(const PressureLaw& l, double z) {
  if (!(z > 0.0)) return 0.0;
  const double n = l.exponent;
  const double virgin = l.modulus * std::pow(z, n + 1.0) / (n + 1.0);  // integral of eq. 3.2
  if (l.virgin()) return virgin;
  double history = 0.0;
  if (z > l.rut_m) {
    const double top = std::min(z, l.deepest_m);
    history = 0.5 * l.stiffness * (top - l.rut_m) * (top - l.rut_m);
    if (z > l.deepest_m) {
      const double zu = l.deepest_m;
      history += l.pressure_Pa * (z - zu) +
                 l.modulus * ((std::pow(z, n + 1.0) - std::pow(zu, n + 1.0)) / (n + 1.0) - std::pow(zu, n) * (z - zu));
    }
  }
  return (1.0 - l.weight) * virgin + l.weight * history;
}

SoilProfile SoilProfile::uniform(double weight, const LoadHistory& h) {
  SoilProfile p;
  p.rows = 1;
  p.weight[0] = static_cast<float>(weight);
  p.deepest_m[0] = static_cast<float>(h.deepest_m);
  p.pressure_Pa[0] = static_cast<float>(h.pressure_Pa);
  p.virgin = !(weight > 0.0) || h.virgin();
  return p;
}

double SoilProfile::at(double x_m, LoadHistory& h) const {
  h = LoadHistory{};
  if (virgin || rows <= 0) return 0.0;
  const double f = std::clamp((direction * x_m - first_m) / spacing_m, 0.0, static_cast<double>(rows - 1));
  const int i = std::min(static_cast<int>(f), rows - 2 < 0 ? 0 : rows - 2);
  const double t = rows > 1 ? f - i : 0.0;
  const int j = rows > 1 ? i + 1 : i;
  // Interpolated as sums over the width (weight, weight z_u, weight p_u), so that a virgin row
  // beside a rutted one thins the history's share, not its depth.
  const double w = (1.0 - t) * weight[i] + t * weight[j];
  if (!(w > 0.0)) return 0.0;
  h.deepest_m = ((1.0 - t) * weight[i] * deepest_m[i] + t * weight[j] * deepest_m[j]) / w;
  h.pressure_Pa = ((1.0 - t) * weight[i] * pressure_Pa[i] + t * weight[j] * pressure_Pa[j]) / w;
  return w;
}

}  // namespace offroad::tyre
