#include "scenarios/commands/validation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "scenarios/spec/parameter_files.h"
#include "scenarios/run/steady_pull.h"
#include "scenarios/spec/tractor_file.h"
#include "scenarios/commands/tyre_profile.h"
#include "tyre/model_registry.h"
#include "tyre/root_find.h"
#include "tyre/soil.h"
#include "vehicle/tractor.h"

namespace offroad::scenarios {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// ---------------------------------------------------------------------------------------------
// Shipped data, loaded as `offroad tyre` loads it, and the models through the registry.

const tyre::TyreSpec& front_tyre() {
  static const tyre::TyreSpec spec = load_tyre("7.50x18-table-4.1");
  return spec;
}
const tyre::Soil& loam() {  // Table 4.1 as printed
  static const tyre::Soil soil = load_soil("sandy-loam-table-4.1");
  return soil;
}
const tyre::Soil& concrete() {  // dry concrete, mu 0.8
  static const tyre::Soil soil = load_soil("concrete-dry");
  return soil;
}

std::unique_ptr<tyre::TyreModel> make_model(std::string_view name, const tyre::TyreSpec& spec, const tyre::Soil& soil) {
  const tyre::ModelInfo* info = tyre::find_model(name);
  if (info == nullptr) throw std::runtime_error("no model named '" + std::string(name) + "'");
  return info->make(spec, soil);
}

std::string fmt(double v, int digits = 4) {
  char buf[48];
  // Whole numbers and values from 1000 up print in full (20000, 12630), not as 2e+04.
  if ((v == std::round(v) || std::abs(v) >= 1e3) && std::abs(v) < 1e7) std::snprintf(buf, sizeof buf, "%.0f", v);
  else std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string fmt_list(const std::vector<double>& v, int digits = 4) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : ", ") + fmt(x, digits);
  return out;
}

// The forces at a point, with every quantity the claim reads present and the solve ok; anything
// else is an error of the claim (shown as a failure with this message).
struct Point {
  double fx, fy, mz;
  tyre::TyreForces all;
  // The shear part of the net Fx (tyre/tyre_model.h): the seed's closed forms and chapter 4's
  // figures are sums of shear stresses, without the compaction resistance the models add.
  double shear_x() const { return fx + all.rolling_resistance_N.value_or(0.0); }
};
Point evaluate(const tyre::TyreModel& m, double slip, double alpha_rad, double load_N) {
  const tyre::TyreForces f = m.evaluate({slip, alpha_rad, load_N, 1.0});
  const std::string where = std::string(m.name()) + " at s = " + fmt(slip) + ", alpha = " + fmt(alpha_rad / kDeg) +
                            " deg, W = " + fmt(load_N) + " N";
  if (f.status != tyre::SolveStatus::ok)
    throw std::runtime_error("solver status " + std::string(tyre::to_string(f.status)) + " at " + where);
  return {f.fx_N.value_or(std::nan("")), f.fy_N.value_or(std::nan("")), f.mz_Nm.value_or(std::nan("")), f};
}
double fx_of(const tyre::TyreModel& m, double s, double a, double w) {
  const Point p = evaluate(m, s, a, w);
  if (!p.all.fx_N) throw std::runtime_error(std::string(m.name()) + " gives no Fx");
  return p.fx;
}
double shear_fx_of(const tyre::TyreModel& m, double s, double a, double w) {
  const Point p = evaluate(m, s, a, w);
  if (!p.all.fx_N) throw std::runtime_error(std::string(m.name()) + " gives no Fx");
  return p.shear_x();
}
double fy_of(const tyre::TyreModel& m, double s, double a, double w) {
  const Point p = evaluate(m, s, a, w);
  if (!p.all.fy_N) throw std::runtime_error(std::string(m.name()) + " gives no Fy");
  return p.fy;
}
std::vector<double> range(double start, double stop, double step) {
  std::vector<double> v;
  for (int i = 0;; ++i) {
    const double x = start + i * step;
    if (x > stop + 1e-9 * std::abs(step)) break;
    v.push_back(x);
  }
  return v;
}

// The largest error seen and where.
struct WorstError {
  double value = 0.0;
  std::string where;
  void add(double error, const std::string& at) {
    if (std::isnan(value)) return;  // a NaN, once seen, stays: it fails every tolerance
    if (std::isnan(error) || error > value) {
      value = error;
      where = at;
    }
  }
  std::string text(const std::string& what) const { return what + " " + fmt(value, 3) + (where.empty() ? "" : " (at " + where + ")"); }
};

// ---------------------------------------------------------------------------------------------
// Oracles: the seed's closed forms written out here, from the equations, not from tyre/.

// Kinematic displacement gradient of a tread point (eq. 4.6/4.7 in traction; braking eq. 4.4/4.5
// with the skid's magnitude, i.e. s/(1 + s) and tan(alpha)/(1 + s) for a signed s < 0; see
// docs/models.md section 1).
std::pair<double, double> gradient(double s, double alpha) {
  if (s >= 0.0) return {s, (1.0 - s) * std::tan(alpha)};
  return {s / (1.0 + s), std::tan(alpha) / (1.0 + s)};
}

double contact_b() { return front_tyre().contact_width_m; }
double contact_l() { return front_tyre().contact_length_m; }

// Grecenko, eq. 2.29-2.34: U = b l tau_m [1 - (1 - e^-J)/J], J = u l / K, along the displacement.
std::pair<double, double> grecenko_closed_form(const tyre::Soil& soil, double s, double alpha, double w) {
  const double b = contact_b(), l = contact_l();
  const double tau_m = soil.cohesion_Pa + w / (b * l) * std::tan(soil.friction_angle_rad);  // eq. 2.30
  const auto [gx, gy] = gradient(s, alpha);
  const double u = std::hypot(gx, gy);  // eq. 2.34 in traction
  if (u == 0.0) return {0.0, 0.0};
  const long double j = static_cast<long double>(u) * l / soil.shear_deformation_modulus_m;
  const double fraction = static_cast<double>(1.0L - (1.0L - std::exp(-j)) / j);  // eq. 2.29 / 2.31
  const double resultant = b * l * tau_m * fraction;
  return {resultant * gx / u, resultant * gy / u};
}

// Road model of eq. 2.49-2.53 (Dugoff's patch, friction the only limit): the elastic stress grows
// linearly to lambda_s = mu sigma / |tau_e'|, then mu sigma along the kinematic displacement.
std::pair<double, double> road_model(double mu, double cx, double cy, double s, double alpha, double w) {
  const double b = contact_b(), l = contact_l();
  const auto [gx, gy] = gradient(s, alpha);
  const double ex = cx * gx, ey = cy * gy, slope = std::hypot(ex, ey), gn = std::hypot(gx, gy);
  if (gn == 0.0) return {0.0, 0.0};
  const double sigma = w / (b * l);
  const double ls = std::min(l, mu * sigma / slope);  // eq. 2.49
  const double sliding = mu * sigma * (l - ls);
  return {b * (ex * ls * ls / 2.0 + sliding * gx / gn), b * (ey * ls * ls / 2.0 + sliding * gy / gn)};
}

// Dugoff, Fancher and Segel's closed form: C_s = C'x b l^2/2, C_a = C'y b l^2/2,
// L = mu W / (2 |(C_s gx, C_a gy)|), f = L (2 - L) below 1, else 1.
std::pair<double, double> dugoff(double mu, double cx, double cy, double s, double alpha, double w) {
  const double b = contact_b(), l = contact_l();
  const auto [gx, gy] = gradient(s, alpha);
  const double cs = cx * b * l * l / 2.0, ca = cy * b * l * l / 2.0;
  const double demand = std::hypot(cs * gx, ca * gy);
  if (demand == 0.0) return {0.0, 0.0};
  const double lam = mu * w / (2.0 * demand);
  const double f = lam < 1.0 ? lam * (2.0 - lam) : 1.0;
  return {cs * gx * f, ca * gy * f};
}

// ---------------------------------------------------------------------------------------------
// Helpers of the trend claims.

// Curves y(x) for several values of a parameter; checks that at every x of `xs_checked` the
// curves are in strictly rising (or falling) order of the parameter.
struct Family {
  std::vector<double> parameter;
  std::vector<std::vector<double>> y;  // y[k][i]: parameter k, x i
};
struct OrderResult {
  bool ok = true;
  std::string violation;
};
OrderResult check_order(const Family& f, const std::vector<double>& xs, bool rising, const std::string& x_name,
                        const std::string& p_name, double x_scale = 1.0) {
  OrderResult r;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    for (std::size_t k = 0; k + 1 < f.parameter.size(); ++k) {
      const double a = f.y[k][i], b = f.y[k + 1][i];
      const bool holds = rising ? b > a : b < a;
      if (!holds && r.ok) {
        r.ok = false;
        r.violation = "not at " + x_name + " = " + fmt(xs[i] * x_scale) + ", " + p_name + " " + fmt(f.parameter[k]) +
                      " -> " + fmt(f.parameter[k + 1]) + ": " + fmt(a) + " -> " + fmt(b);
      }
    }
  }
  return r;
}

PlotSeries series(std::string title, const std::vector<double>& x, const std::vector<double>& y, double xs = 1.0,
                  double ys = 1.0, bool dashed = false) {
  PlotSeries p{std::move(title), {}, dashed};
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) p.points.push_back({x[i] * xs, y[i] * ys});
  return p;
}

// Index of the value of `xs` nearest to x.
std::size_t index_of(const std::vector<double>& xs, double x) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < xs.size(); ++i)
    if (std::abs(xs[i] - x) < std::abs(xs[best] - x)) best = i;
  return best;
}

// ---------------------------------------------------------------------------------------------
// Tyre closed forms.

ClaimOutcome bekker_pressure_sinkage() {
  const tyre::Soil& s = loam();
  const double b = contact_b();
  WorstError err;
  for (double z : {0.002, 0.01, 0.03, 0.07, 0.15}) {
    const double p = (s.cohesive_modulus / b + s.frictional_modulus) * std::pow(z, s.sinkage_exponent);
    err.add(std::abs(tyre::bekker_pressure(s, b, z) - p) / p, "z = " + fmt(z) + " m");
    err.add(std::abs(tyre::bekker_sinkage(s, b, p) - z) / z, "inverse, z = " + fmt(z) + " m");
  }
  return {err.text("max relative error"), "p = (K_c/b + K_phi) z^n with the soil file's K_c, K_phi, n; the inverse returns z",
          err.value <= 1e-12, {}};
}

ClaimOutcome janosi_shear() {
  const tyre::Soil& s = loam();
  WorstError err;
  for (double sigma : {10e3, 70e3, 200e3}) {
    for (double j : {1e-4, 0.005, 0.029, 0.1, 0.5}) {
      const double tau = (s.cohesion_Pa + sigma * std::tan(s.friction_angle_rad)) *
                         (1.0 - std::exp(-j / s.shear_deformation_modulus_m));
      err.add(std::abs(tyre::janosi_shear_stress(s, sigma, j) - tau) / tau,
              "sigma = " + fmt(sigma / 1e3) + " kPa, j = " + fmt(j) + " m");
    }
  }
  return {err.text("max relative error"), "tau = (c + sigma tan phi)(1 - e^(-j/K)) with the soil file's c, phi, K",
          err.value <= 1e-12, {}};
}

// The grid of the closed-form comparisons: traction and braking, straight and at slip angles.
const std::vector<double> kGridSlips = {-0.6, -0.2, -0.05, 0.02, 0.1, 0.3, 0.6, 0.9};
const std::vector<double> kGridAlphasDeg = {0.0, 2.0, 8.0, 20.0, 40.0};

ClaimOutcome grecenko_closed_form_claim() {
  const auto m = make_model("grecenko", front_tyre(), loam());
  WorstError err;
  for (double s : kGridSlips) {
    for (double a : kGridAlphasDeg) {
      const auto [ex, ey] = grecenko_closed_form(loam(), s, a * kDeg, 5200.0);
      const Point p = evaluate(*m, s, a * kDeg, 5200.0);
      const double scale = std::hypot(ex, ey);
      err.add(std::hypot(p.shear_x() - ex, p.fy - ey) / scale, "s = " + fmt(s) + ", alpha = " + fmt(a) + " deg");
    }
  }
  return {err.text("max error / resultant"),
          "U = b l tau_m [1 - (1 - e^-J)/J], J = u l/K, along (gx, gy); Table 4.1 soil and patch, 5.2 kN",
          err.value <= 1e-9, {}};
}

ClaimOutcome grecenko_equivalence() {
  const auto m = make_model("grecenko", front_tyre(), loam());
  WorstError err;
  for (double x : {0.02, 0.1, 0.25, 0.6, 1.0}) {
    const double fx = shear_fx_of(*m, x, 0.0, 5200.0);
    const double fy = fy_of(*m, 0.0, std::atan(x), 5200.0);
    err.add(std::abs(fx - fy) / fx, "x = " + fmt(x));
  }
  return {err.text("max relative difference"), "Fx(s = x, alpha = 0) = Fy(s = 0, tan alpha = x)", err.value <= 1e-12, {}};
}

ClaimOutcome extended_stiff_limit() {
  tyre::TyreSpec spec = front_tyre();
  spec.longitudinal_stiffness_N_per_m3 = spec.lateral_stiffness_N_per_m3 = 1e13;
  const auto m = make_model("extended", spec, loam());
  WorstError err;
  for (double s : kGridSlips) {
    for (double a : kGridAlphasDeg) {
      const auto [gx, gy] = grecenko_closed_form(loam(), s, a * kDeg, 5200.0);
      const Point p = evaluate(*m, s, a * kDeg, 5200.0);
      err.add(std::hypot(p.shear_x() - gx, p.fy - gy) / std::hypot(gx, gy), "s = " + fmt(s) + ", alpha = " + fmt(a) + " deg");
    }
  }
  return {err.text("max error / resultant"), "Grecenko's closed form (eq. 2.29-2.34) at C'x = C'y = 1e13 N/m^3",
          err.value <= 0.005, {}};
}

ClaimOutcome extended_initial_slopes() {
  // A soil whose strength never limits (c = 1e12 Pa) and which is stiff (K = 1e-9 m): the tread
  // stress grows as C' x g along the patch, a triangle carrying C' b l^2 g / 2.
  tyre::Soil strong = loam();
  strong.cohesion_Pa = 1e12;
  strong.shear_deformation_modulus_m = 1e-9;
  const tyre::TyreSpec& t = front_tyre();
  const auto m = make_model("extended", t, strong);
  const double h = 1e-4;
  const double cs = shear_fx_of(*m, h, 0.0, 5200.0) / h, ca = fy_of(*m, 0.0, h, 5200.0) / h;
  const double b = t.contact_width_m, l = t.contact_length_m;
  const double cs_expected = t.longitudinal_stiffness_N_per_m3 * b * l * l / 2.0;
  const double ca_expected = t.lateral_stiffness_N_per_m3 * b * l * l / 2.0;
  const double err = std::max(std::abs(cs / cs_expected - 1.0), std::abs(ca / ca_expected - 1.0));
  return {"C_s = " + fmt(cs / 1e3) + " kN, C_alpha = " + fmt(ca / 1e3) + " kN/rad",
          "C'x b l^2/2 = " + fmt(cs_expected / 1e3) + " kN, C'y b l^2/2 = " + fmt(ca_expected / 1e3) + " kN/rad",
          err <= 1e-3, {}};
}

ClaimOutcome jurkat_brady_road() {
  const tyre::TyreSpec& t = front_tyre();
  const auto m = make_model("jurkat-brady", t, concrete());
  const double mu = concrete().friction_coefficient;
  WorstError err;
  for (double s : kGridSlips) {
    for (double a : kGridAlphasDeg) {
      const auto [ex, ey] = road_model(mu, t.longitudinal_stiffness_N_per_m3, t.lateral_stiffness_N_per_m3, s, a * kDeg, 5200.0);
      const Point p = evaluate(*m, s, a * kDeg, 5200.0);
      err.add(std::hypot(p.shear_x() - ex, p.fy - ey) / 5200.0, "s = " + fmt(s) + ", alpha = " + fmt(a) + " deg");
    }
  }
  return {err.text("max error / W"),
          "eq. 2.49-2.53 written out: elastic triangle to lambda_s = mu sigma/|tau_e'|, then mu sigma; dry concrete mu = " +
              fmt(mu),
          err.value <= 1e-9, {}};
}

ClaimOutcome jurkat_brady_dugoff() {
  tyre::TyreSpec t = front_tyre();
  t.lateral_stiffness_N_per_m3 = t.longitudinal_stiffness_N_per_m3;
  const auto m = make_model("jurkat-brady", t, concrete());
  const double mu = concrete().friction_coefficient, c = t.longitudinal_stiffness_N_per_m3;
  WorstError err;
  for (double s : kGridSlips) {
    for (double a : kGridAlphasDeg) {
      const auto [ex, ey] = dugoff(mu, c, c, s, a * kDeg, 5200.0);
      const Point p = evaluate(*m, s, a * kDeg, 5200.0);
      err.add(std::hypot(p.shear_x() - ex, p.fy - ey) / 5200.0, "s = " + fmt(s) + ", alpha = " + fmt(a) + " deg");
    }
  }
  return {err.text("max error / W"), "Dugoff's f(L) = L (2 - L) closed form, C'y = C'x, dry concrete", err.value <= 1e-9, {}};
}

ClaimOutcome empirical_ellipse() {
  const tyre::TyreSpec& t = front_tyre();
  const tyre::EmpiricalConstants& c = t.empirical;
  const auto m = make_model("empirical", t, loam());
  WorstError err;
  for (double s : {-0.4, -0.1, 0.0, 0.05, 0.15, 0.5}) {
    for (double a : {0.0, 3.0, 12.0, 30.0}) {
      const double cot = std::copysign(c.traction_coefficient_max * (1.0 - std::exp(-c.traction_shape_factor * std::abs(s))), s);
      const double ratio = cot / c.traction_coefficient_max;
      const double lfc_max = c.lateral_force_coefficient_max * std::sqrt(1.0 - ratio * ratio);  // eq. 2.11
      const double lfc = lfc_max * (1.0 - std::exp(-c.lateral_shape_factor_per_rad * a * kDeg));  // eq. 2.2
      const Point p = evaluate(*m, s, a * kDeg, 5200.0);
      err.add(std::hypot(p.shear_x() - cot * 5200.0, p.fy - lfc * 5200.0) / 5200.0, "s = " + fmt(s) + ", alpha = " + fmt(a) + " deg");
    }
  }
  return {err.text("max error / W"), "LFC = LFC'max sqrt(1 - (COT/COTmax)^2)(1 - e^(-B alpha)), COT = COTmax (1 - e^(-B_s |s|)); tyre file's constants",
          err.value <= 1e-12, {}};
}

ClaimOutcome empirical_locked() {
  const tyre::TyreSpec& t = front_tyre();
  const tyre::EmpiricalConstants& c = t.empirical;
  const auto m = make_model("empirical", t, loam());
  WorstError err;
  for (double a : {0.0, 10.0, 30.0, 60.0}) {
    const double lfc = c.lateral_force_coefficient_max, cot = c.traction_coefficient_max, ar = a * kDeg;
    const double r = 5200.0 * cot * lfc /
                     std::sqrt(lfc * lfc * std::cos(ar) * std::cos(ar) + cot * cot * std::sin(ar) * std::sin(ar));
    const Point p = evaluate(*m, -1.0, ar, 5200.0);
    // Opposite the sliding velocity (cos alpha, -sin alpha) of the contact point.
    err.add(std::hypot(p.shear_x() + r * std::cos(ar), p.fy - r * std::sin(ar)) / 5200.0, "alpha = " + fmt(a) + " deg");
  }
  return {err.text("max error / W"), "resultant W COTmax LFC'max / sqrt(LFC'^2 cos^2 alpha + COTmax^2 sin^2 alpha) against the sliding",
          err.value <= 1e-12, {}};
}

ClaimOutcome empirical_krick() {
  tyre::TyreSpec t = front_tyre();
  t.models.empirical_combination = tyre::EllipseCombination::krick_linear;
  const tyre::EmpiricalConstants& c = t.empirical;
  const auto m = make_model("empirical", t, loam());
  WorstError err;
  for (double s : {-0.2, -0.05, 0.05, 0.2}) {
    for (double a : {1.0, 3.0, 6.0}) {
      const double w = 5200.0;
      const double fx = std::copysign(c.traction_coefficient_max * (1.0 - std::exp(-c.traction_shape_factor * std::abs(s))), s) * w;
      const double c_alpha = c.lateral_shape_factor_per_rad * c.lateral_force_coefficient_max * w;
      const double fy = (1.0 - c.krick_coefficient_per_N * fx) * c_alpha * a * kDeg;  // eq. 2.10
      const Point p = evaluate(*m, s, a * kDeg, w);
      err.add(std::hypot(p.shear_x() - fx, p.fy - fy) / w, "s = " + fmt(s) + ", alpha = " + fmt(a) + " deg");
    }
  }
  return {err.text("max error / W"), "Fy = (1 - C_T Fx) C_alpha alpha, C_alpha = B LFC'max W; tyre file's C_T", err.value <= 1e-12, {}};
}

ClaimOutcome empirical_mobility_fits() {
  // eq. 2.3: EMOB = (C b d / W) sqrt(delta/h) / (1 + b/(2d)); fits eq. 2.5-2.9, LFCmax kept in
  // [0.05, 1.5] (docs/models.md, section 3).
  tyre::Soil soil = loam();
  soil.cone_index_Pa = 300e3;
  const tyre::TyreSpec base = front_tyre();
  WorstError err;
  struct Fit {
    tyre::MobilityFit fit;
    const char* name;
  };
  for (const Fit f : {Fit{tyre::MobilityFit::gee_clough, "Gee-Clough"}, Fit{tyre::MobilityFit::mcallister_crossply, "McAllister cross-ply"},
                      Fit{tyre::MobilityFit::mcallister_radial, "McAllister radial"}}) {
    tyre::TyreSpec t = base;
    t.models.empirical_mobility_fit = f.fit;
    const auto m = make_model("empirical", t, soil);
    for (double w : {4000.0, 5200.0, 8000.0}) {
      const double b = t.section_width_m, d = 2.0 * t.unloaded_radius_m;
      const double emob = soil.cone_index_Pa * b * d / w * std::sqrt(t.deflection_m / t.section_height_m) / (1.0 + b / (2.0 * d));
      double lfc_max = t.empirical.lateral_force_coefficient_max, slope = 0.0;
      if (f.fit == tyre::MobilityFit::gee_clough) {
        lfc_max = 0.89 - 0.14 * emob;  // eq. 2.5
        slope = 2.18 + 0.38 * emob;    // eq. 2.6: B LFCmax
      } else if (f.fit == tyre::MobilityFit::mcallister_crossply) {
        lfc_max = 0.69 / emob + 0.61;  // eq. 2.7
        slope = 2.34 + 0.088 * emob;   // eq. 2.8
      } else {
        slope = 2.79 + 0.16 * emob;    // eq. 2.9
      }
      lfc_max = std::clamp(lfc_max, 0.05, 1.5);
      const double a = 10.0 * kDeg;
      const double expected = w * lfc_max * (1.0 - std::exp(-slope / lfc_max * a));
      err.add(std::abs(fy_of(*m, 0.0, a, w) - expected) / w, std::string(f.name) + ", W = " + fmt(w / 1e3) + " kN");
    }
  }
  return {err.text("max error / W"), "LFC = LFCmax (1 - e^(-B alpha)) with LFCmax, B LFCmax from the fits at EMOB of eq. 2.3 (C = 300 kPa)",
          err.value <= 1e-12, {}};
}

ClaimOutcome schwanghart_stiff_limit() {
  tyre::TyreSpec t = front_tyre();
  t.tread_stiffness_N_per_m3 = 1e13;
  t.models.schwanghart_pressure = tyre::PressureDistribution::constant;
  t.models.schwanghart_sidewall = false;
  const auto m = make_model("schwanghart", t, loam());
  WorstError err;
  for (double a : {1.0, 5.0, 15.0, 30.0}) {
    const double expected = grecenko_closed_form(loam(), 0.0, a * kDeg, 5200.0).second;
    err.add(std::abs(fy_of(*m, 0.0, a * kDeg, 5200.0) - expected) / expected, "alpha = " + fmt(a) + " deg");
  }
  return {err.text("max relative error"), "Grecenko's Fy at s = 0 (u = tan alpha), C' = 1e13 N/m^3, constant pressure, no sidewall",
          err.value <= 0.005, {}};
}

// ---------------------------------------------------------------------------------------------
// Trends of the extended model (chapter 4), Table 4.1 at 5.2 kN.

const std::vector<double> kStiffnesses_kN = {500.0, 750.0, 1000.0, 1500.0, 20000.0};  // Fig. 6.8
const std::vector<double> kModuli_m = {0.01, 0.029, 0.05, 0.1};

std::unique_ptr<tyre::TyreModel> extended_with(double stiffness, double modulus_m) {
  tyre::TyreSpec t = front_tyre();
  if (stiffness > 0.0) t.longitudinal_stiffness_N_per_m3 = t.lateral_stiffness_N_per_m3 = stiffness;
  tyre::Soil soil = loam();
  if (modulus_m > 0.0) soil.shear_deformation_modulus_m = modulus_m;
  return make_model("extended", t, soil);
}

// Curves of a family of extended models: lateral (Fy/W against alpha at s = 0) or longitudinal
// (Fx/W against s at alpha = 0).
ClaimOutcome extended_family(const std::vector<double>& params, bool stiffness, bool lateral) {
  const std::vector<double> xs = lateral ? range(0.0, 45.0, 1.0) : range(0.0, 1.0, 0.02);
  Family fam;
  PlotPanel panel;
  panel.title = std::string(lateral ? "Lateral force coefficient" : "Longitudinal force coefficient") + ", extended model, " +
                (stiffness ? "C'x = C'y varied" : "K varied") + " (W = 5.2 kN)";
  panel.xlabel = lateral ? "slip angle (deg), s = 0" : "slip s (%), alpha = 0";
  panel.ylabel = lateral ? "F_y / W" : "F_x / W";
  for (double p : params) {
    const auto m = stiffness ? extended_with(p * 1e3, 0.0) : extended_with(0.0, p);
    std::vector<double> y;
    for (double x : xs) y.push_back(lateral ? fy_of(*m, 0.0, x * kDeg, 5200.0) / 5200.0 : shear_fx_of(*m, x, 0.0, 5200.0) / 5200.0);
    fam.parameter.push_back(p);
    fam.y.push_back(y);
    panel.series.push_back(series(stiffness ? "C' = " + fmt(p) + " kN/m^3" : "K = " + fmt(p * 1e3) + " mm", xs, y,
                                  lateral ? 1.0 : 100.0));
  }
  if (stiffness) {  // the limit the curves approach (section 4.4, Fig. 6.8)
    std::vector<double> y;
    for (double x : xs)
      y.push_back((lateral ? grecenko_closed_form(loam(), 0.0, x * kDeg, 5200.0).second
                           : grecenko_closed_form(loam(), x, 0.0, 5200.0).first) / 5200.0);
    panel.series.push_back(series("Grecenko (rigid tyre)", xs, y, lateral ? 1.0 : 100.0, 1.0, true));
  }
  const std::vector<double> checked(xs.begin() + 1, xs.end());
  Family at_checked = fam;
  for (auto& y : at_checked.y) y.erase(y.begin());
  const OrderResult r = check_order(at_checked, checked, stiffness, lateral ? "alpha" : "s", stiffness ? "C'" : "K");
  const std::size_t i = lateral ? index_of(xs, 10.0) : index_of(xs, 0.1);
  std::vector<double> at;
  for (const auto& y : fam.y) at.push_back(y[i]);
  const std::string where = lateral ? "LFC(10 deg)" : "COT(s = 0.1)";
  return {where + " = " + fmt_list(at, 3) + " for " + (stiffness ? "C' = " : "K = ") + fmt_list(params) +
              (stiffness ? " kN/m^3" : " m") + (r.ok ? "" : "; " + r.violation),
          std::string(stiffness ? "rises" : "falls") + " with " + (stiffness ? "C'" : "K") + " at every " +
              (lateral ? "slip angle 1-45 deg" : "slip 2-100 %"),
          r.ok, {panel}};
}

ClaimOutcome fig_4_5() { return extended_family(kStiffnesses_kN, true, true); }
ClaimOutcome fig_4_6() { return extended_family(kStiffnesses_kN, true, false); }
ClaimOutcome fig_4_7() { return extended_family(kModuli_m, false, true); }
ClaimOutcome fig_4_8() { return extended_family(kModuli_m, false, false); }

ClaimOutcome fig_4_9_lateral() {
  const auto m = make_model("extended", front_tyre(), loam());
  const std::vector<double> slips = {0.0, 0.1, 0.2, 0.4, 0.6, 0.8, 1.0};
  const std::vector<double> alphas = range(1.0, 45.0, 1.0);
  Family fam;
  PlotPanel panel{"Lateral force coefficient against slip angle, extended model (Fig. 4.9), W = 5.2 kN",
                  "slip angle (deg)", "F_y / W", {}};
  for (double s : slips) {
    std::vector<double> y;
    for (double a : alphas) y.push_back(fy_of(*m, s, a * kDeg, 5200.0) / 5200.0);
    fam.parameter.push_back(s);
    fam.y.push_back(y);
    panel.series.push_back(series("s = " + fmt(s * 100.0) + " %", alphas, y));
  }
  const OrderResult r = check_order(fam, alphas, false, "alpha", "s");
  std::vector<double> at;
  for (const auto& y : fam.y) at.push_back(y[index_of(alphas, 20.0)]);
  return {"LFC(20 deg) = " + fmt_list(at, 3) + " for s = 0-100 %" + (r.ok ? "" : "; " + r.violation),
          "falls as slip grows at every slip angle 1-45 deg", r.ok, {panel}};
}

ClaimOutcome fig_4_9_longitudinal() {
  const auto m = make_model("extended", front_tyre(), loam());
  const std::vector<double> alphas = {0.0, 10.0, 20.0, 30.0, 45.0};
  // Up to 96 %: at s = 1 the lateral displacement (1 - s) tan(alpha) of eq. 4.7 vanishes, so the
  // slip angle cannot matter there by the definition of slip.
  const std::vector<double> slips = range(0.02, 0.96, 0.02);
  Family fam;
  PlotPanel panel{"Longitudinal force coefficient against slip, extended model (Fig. 4.9), W = 5.2 kN", "slip s (%)",
                  "F_x / W", {}};
  for (double a : alphas) {
    std::vector<double> y;
    for (double s : slips) y.push_back(shear_fx_of(*m, s, a * kDeg, 5200.0) / 5200.0);
    fam.parameter.push_back(a);
    fam.y.push_back(y);
    panel.series.push_back(series("alpha = " + fmt(a) + " deg", slips, y, 100.0));
  }
  const OrderResult r = check_order(fam, slips, false, "s", "alpha");
  std::vector<double> at;
  for (const auto& y : fam.y) at.push_back(y[index_of(slips, 0.3)]);
  return {"COT(s = 0.3) = " + fmt_list(at, 3) + " for alpha = " + fmt_list(alphas) + " deg" + (r.ok ? "" : "; " + r.violation),
          "falls as the slip angle grows at every slip 2-96 %", r.ok, {panel}};
}

// ---------------------------------------------------------------------------------------------
// Trends of the spoke model (chapters 5-7): the 7.50 x 18 tyre on the Table 4.1 loam unless stated.

std::unique_ptr<tyre::TyreModel> spoke_on(const tyre::Soil& soil) { return make_model("spoke", front_tyre(), soil); }

const std::vector<double> kCarpetLoads_N = {2e3, 4e3, 6e3, 8e3, 10e3};

ClaimOutcome fig_5_14() {
  const auto m = spoke_on(loam());
  const std::vector<double> alphas = range(0.0, 30.0, 2.5);
  PlotPanel panel{"Lateral force against slip angle by load, spoke model, loam (Fig. 5.14), s = 0", "slip angle (deg)",
                  "F_y (kN)", {}};
  bool ok = true;
  std::string violation;
  std::vector<double> at10;
  for (double w : kCarpetLoads_N) {
    std::vector<double> y;
    for (double a : alphas) y.push_back(fy_of(*m, 0.0, a * kDeg, w));
    for (std::size_t i = 1; i < y.size(); ++i)
      if (!(y[i] > y[i - 1]) && ok) {
        ok = false;
        violation = "not at W = " + fmt(w / 1e3) + " kN, alpha " + fmt(alphas[i - 1]) + " -> " + fmt(alphas[i]) + " deg";
      }
    at10.push_back(y[index_of(alphas, 10.0)]);
    panel.series.push_back(series("W = " + fmt(w / 1e3) + " kN", alphas, y, 1.0, 1e-3));
  }
  return {"Fy(10 deg) = " + fmt_list(at10) + " N at W = 2-10 kN" + (ok ? "" : "; " + violation),
          "Fy rises with slip angle over 0-30 deg at every load 2-10 kN (section 7.3)", ok, {panel}};
}

ClaimOutcome fig_5_15() {
  const auto m = spoke_on(loam());
  const std::vector<double> slips = range(0.0, 0.9, 0.05);
  PlotPanel panel{"Longitudinal force against slip by load, spoke model, loam (Fig. 5.15), alpha = 0", "slip s (%)",
                  "F_x (kN)", {}};
  bool ok = true;
  std::string violation;
  std::vector<double> at30;
  for (double w : kCarpetLoads_N) {
    std::vector<double> y;
    for (double s : slips) y.push_back(fx_of(*m, s, 0.0, w));
    for (std::size_t i = 1; i < y.size(); ++i)
      if (!(y[i] > y[i - 1]) && ok) {
        ok = false;
        violation = "not at W = " + fmt(w / 1e3) + " kN, s " + fmt(slips[i - 1]) + " -> " + fmt(slips[i]);
      }
    at30.push_back(y[index_of(slips, 0.3)]);
    panel.series.push_back(series("W = " + fmt(w / 1e3) + " kN", slips, y, 100.0, 1e-3));
  }
  return {"Fx(s = 0.3) = " + fmt_list(at30) + " N at W = 2-10 kN" + (ok ? "" : "; " + violation),
          "Fx rises with slip over 0-90 % at every load 2-10 kN (section 7.4)", ok, {panel}};
}

// Grounds of Figs. 6.34-6.37: the loam at K_phi = 1515 (as printed), 4500 and 20000 kN/m^(n+2),
// and the hard-surface limit (dry concrete).
struct Ground {
  std::string name;
  tyre::Soil soil;
};
std::vector<Ground> stiffening_grounds() {
  std::vector<Ground> g;
  for (double k : {1515.0, 4500.0, 20000.0}) {
    tyre::Soil s = loam();
    s.frictional_modulus = k * 1e3;
    g.push_back({"K_phi = " + fmt(k) + " kN/m^(n+2)", s});
  }
  g.push_back({"dry concrete (mu " + fmt(concrete().friction_coefficient) + ")", concrete()});
  return g;
}

ClaimOutcome ground_family(bool lateral) {
  const std::vector<Ground> grounds = stiffening_grounds();
  const std::vector<double> xs = lateral ? range(0.0, 30.0, 2.5) : range(0.0, 0.8, 0.05);
  const std::vector<double> checked = lateral ? std::vector<double>{2.5, 5.0, 10.0, 15.0, 20.0, 30.0}
                                              : std::vector<double>{0.1, 0.2, 0.3, 0.5, 0.7};
  PlotPanel panel{lateral ? "Lateral force coefficient against slip angle, spoke model (Figs. 6.35/6.37), s = 0, W = 5.2 kN"
                          : "Longitudinal force coefficient against slip, spoke model (Figs. 6.34/6.36), alpha = 0, W = 5.2 kN",
                  lateral ? "slip angle (deg)" : "slip s (%)", lateral ? "F_y / W" : "F_x / W", {}};
  Family fam;
  for (std::size_t k = 0; k < grounds.size(); ++k) {
    const auto m = spoke_on(grounds[k].soil);
    std::vector<double> y, yc;
    for (double x : xs) y.push_back(lateral ? fy_of(*m, 0.0, x * kDeg, 5200.0) : fx_of(*m, x, 0.0, 5200.0));
    for (double x : checked) yc.push_back(y[index_of(xs, x)]);
    fam.parameter.push_back(static_cast<double>(k));
    fam.y.push_back(yc);
    panel.series.push_back(series(grounds[k].name, xs, y, lateral ? 1.0 : 100.0, 1.0 / 5200.0));
  }
  OrderResult r = check_order(fam, checked, true, lateral ? "alpha" : "s", "ground");
  const std::size_t i = lateral ? index_of(checked, 10.0) : index_of(checked, 0.2);
  std::vector<double> at;
  for (const auto& y : fam.y) at.push_back(y[i]);
  return {std::string(lateral ? "Fy(10 deg)" : "Fx(s = 0.2)") + " = " + fmt_list(at) +
              " N for K_phi = 1515, 4500, 20000 kN/m^(n+2), concrete" + (r.ok ? "" : "; " + r.violation + " (grounds in that order, 0-3)"),
          std::string("rises from the loam through stiffer soils to the hard surface at every ") +
              (lateral ? "slip angle 2.5-30 deg" : "slip 10-70 %") + " (section 6.4)",
          r.ok, {panel}};
}

ClaimOutcome fig_6_34() { return ground_family(false); }
ClaimOutcome fig_6_35() { return ground_family(true); }

// Hard ground against the loam at equal load and slip (angle): Figs. 6.36/6.37 carpets.
ClaimOutcome hard_versus_loam(bool lateral) {
  const auto soft = spoke_on(loam());
  const auto hard = spoke_on(concrete());
  const std::vector<double> params = lateral ? std::vector<double>{5.0, 10.0, 20.0, 30.0} : std::vector<double>{0.1, 0.2, 0.3, 0.5};
  PlotPanel panel{lateral ? "Lateral force against load, spoke model (Figs. 6.36/6.37), s = 0: solid concrete, dashed loam"
                          : "Longitudinal force against load, spoke model, alpha = 0: solid concrete, dashed loam",
                  "load W (kN)", lateral ? "F_y (kN)" : "F_x (kN)", {}};
  bool ok = true;
  std::string violation;
  double worst_ratio = 1e300;
  std::string worst_at;
  for (double p : params) {
    std::vector<double> yh, ys;
    for (double w : kCarpetLoads_N) {
      const double h = lateral ? fy_of(*hard, 0.0, p * kDeg, w) : fx_of(*hard, p, 0.0, w);
      const double s = lateral ? fy_of(*soft, 0.0, p * kDeg, w) : fx_of(*soft, p, 0.0, w);
      yh.push_back(h);
      ys.push_back(s);
      const std::string at = (lateral ? "alpha = " + fmt(p) + " deg" : "s = " + fmt(p)) + ", W = " + fmt(w / 1e3) + " kN";
      if (!(h > s) && ok) {
        ok = false;
        violation = "not at " + at + ": " + fmt(h) + " against " + fmt(s) + " N";
      }
      if (s > 0.0 && h / s < worst_ratio) {
        worst_ratio = h / s;
        worst_at = at;
      }
    }
    const std::string name = lateral ? "alpha = " + fmt(p) + " deg" : "s = " + fmt(p * 100.0) + " %";
    const int colour = static_cast<int>(panel.series.size() / 2) + 1;
    panel.series.push_back(series(name + ", concrete", kCarpetLoads_N, yh, 1e-3, 1e-3));
    panel.series.push_back(series(name + ", loam", kCarpetLoads_N, ys, 1e-3, 1e-3, true));
    panel.series[panel.series.size() - 2].line_type = panel.series.back().line_type = colour;
  }
  return {"smallest ratio concrete/loam " + fmt(worst_ratio, 3) + " (at " + worst_at + ")" + (ok ? "" : "; " + violation),
          std::string("concrete gives more ") + (lateral ? "Fy" : "Fx") + " than the loam at every load 2-10 kN and " +
              (lateral ? "slip angle 5-30 deg" : "slip 10-50 %") + " (section 6.4, 5.6(3))",
          ok, {panel}};
}

ClaimOutcome fig_6_36_fx() { return hard_versus_loam(false); }
ClaimOutcome fig_6_37_fy() { return hard_versus_loam(true); }

ClaimOutcome fig_7_3() {
  const auto m = spoke_on(loam());
  const std::vector<double> alphas = {5.0, 10.0, 20.0, 30.0};
  const std::vector<double> loads = range(2e3, 10e3, 1e3);
  PlotPanel panel{"Lateral force against load by slip angle, spoke model, loam (Fig. 7.3), s = 0", "load W (kN)", "F_y (kN)", {}};
  bool ok = true;
  std::string violation;
  std::vector<double> slopes;
  for (double a : alphas) {
    std::vector<double> y;
    for (double w : loads) y.push_back(fy_of(*m, 0.0, a * kDeg, w));
    for (std::size_t i = 1; i < y.size(); ++i)
      if (!(y[i] > y[i - 1]) && ok) {
        ok = false;
        violation = "not at alpha = " + fmt(a) + " deg, W " + fmt(loads[i - 1] / 1e3) + " -> " + fmt(loads[i] / 1e3) + " kN";
      }
    slopes.push_back((y.back() - y.front()) / (loads.back() - loads.front()));
    panel.series.push_back(series("alpha = " + fmt(a) + " deg", loads, y, 1e-3, 1e-3));
  }
  for (std::size_t k = 1; k < slopes.size(); ++k)
    if (!(slopes[k] > slopes[k - 1]) && ok) {
      ok = false;
      violation = "mean slope does not rise from alpha " + fmt(alphas[k - 1]) + " to " + fmt(alphas[k]) + " deg";
    }
  return {"mean dFy/dW over 2-10 kN = " + fmt_list(slopes, 3) + " for alpha = 5, 10, 20, 30 deg" + (ok ? "" : "; " + violation),
          "Fy rises with load at every slip angle, and the slope rises with slip angle (section 7.2)", ok, {panel}};
}

// Section 2.1 (Schwanghart 1968, a 5.50 x 16 in a soil bin): the lateral force coefficient
// Fy/W falls slightly as the load rises from 1 to 4 kN, so that for small load changes a constant
// figure may be assumed. Checked on the 7.50 x 18 over the same ratio of loads about its own.
ClaimOutcome lfc_load() {
  const auto m = spoke_on(loam());
  const std::vector<double> alphas = {5.0, 10.0, 20.0};
  const std::vector<double> loads = range(1.3e3, 5.2e3, 1.3e3);
  PlotPanel panel{"Lateral force coefficient against load, spoke model, loam, s = 0 (section 2.1)", "load W (kN)",
                  "F_y / W", {}};
  bool ok = true;
  std::string measured, violation;
  for (double a : alphas) {
    std::vector<double> lfc;
    for (double w : loads) lfc.push_back(fy_of(*m, 0.0, a * kDeg, w) / w);
    for (std::size_t i = 1; i < lfc.size(); ++i)
      if (!(lfc[i] < lfc[i - 1]) && ok) {
        ok = false;
        violation = "; not falling at alpha = " + fmt(a) + " deg, W " + fmt(loads[i - 1] / 1e3) + " -> " + fmt(loads[i] / 1e3) + " kN";
      }
    const double fall = 1.0 - lfc.back() / lfc.front();
    if (!(fall <= 0.25) && ok) {
      ok = false;
      violation = "; falls by " + fmt(100.0 * fall) + " % at alpha = " + fmt(a) + " deg";
    }
    measured += (measured.empty() ? "" : "; ") + fmt(a) + " deg: " + fmt_list(lfc, 3);
    panel.series.push_back(series("alpha = " + fmt(a) + " deg", loads, lfc, 1e-3, 1.0));
  }
  return {"Fy/W at W = 1.3, 2.6, 3.9, 5.2 kN, alpha " + measured + violation,
          "falls with load, by at most 25 % over the fourfold load (section 2.1)", ok, {panel}};
}

ClaimOutcome fig_7_4() {
  const auto m = spoke_on(loam());
  const std::vector<double> slips = {0.1, 0.2, 0.3};
  const double w0 = 5200.0;
  const std::vector<double> loads = {0.8 * w0, 0.9 * w0, w0, 1.1 * w0, 1.2 * w0};
  PlotPanel panel{"Longitudinal force against load by slip, spoke model, loam (Fig. 7.4), alpha = 0", "load W (kN)", "F_x (kN)", {}};
  bool ok = true;
  std::string detail;
  for (double s : slips) {
    std::vector<double> y;
    for (double w : loads) y.push_back(fx_of(*m, s, 0.0, w));
    bool rising = true;
    for (std::size_t i = 1; i < y.size(); ++i) rising = rising && y[i] > y[i - 1];
    // Deviation from the straight line through the end points, against Fx at the rated load.
    double dev = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      const double line = y.front() + (y.back() - y.front()) * (loads[i] - loads.front()) / (loads.back() - loads.front());
      dev = std::max(dev, std::abs(y[i] - line));
    }
    const double rel = dev / std::abs(y[2]);
    ok = ok && rising && rel <= 0.05;
    detail += (detail.empty() ? "" : "; ") + std::string("s = ") + fmt(s) + ": Fx = " + fmt(y.front()) + ", " + fmt(y[2]) +
              ", " + fmt(y.back()) + " N at 4.16, 5.2, 6.24 kN" + (rising ? "" : " (not rising)") + ", off line " +
              fmt(rel * 100.0, 2) + " %";
    panel.series.push_back(series("s = " + fmt(s * 100.0) + " %", loads, y, 1e-3, 1e-3));
  }
  return {detail, "Fx rises with load at s = 10, 20, 30 %, linear over +-20 % of 5.2 kN (section 7.2)", ok, {panel}};
}

// -Mz (the aligning moment, positive) against alpha at several loads, s = 0.
struct AligningCurves {
  std::vector<double> alphas;
  std::vector<double> loads;
  std::vector<std::vector<double>> moment;  // -Mz
  std::vector<std::vector<double>> fy;
};
AligningCurves aligning_curves() {
  const auto m = spoke_on(loam());
  AligningCurves c{range(0.0, 45.0, 1.0), kCarpetLoads_N, {}, {}};
  for (double w : c.loads) {
    std::vector<double> mz, fy;
    for (double a : c.alphas) {
      const Point p = evaluate(*m, 0.0, a * kDeg, w);
      if (!p.all.mz_Nm || !p.all.fy_N) throw std::runtime_error("spoke gives no Mz or Fy");
      mz.push_back(-p.mz);
      fy.push_back(p.fy);
    }
    c.moment.push_back(mz);
    c.fy.push_back(fy);
  }
  return c;
}
PlotPanel aligning_panel(const AligningCurves& c) {
  PlotPanel panel{"Aligning moment against slip angle by load, spoke model, loam (Fig. 7.9), s = 0", "slip angle (deg)",
                  "aligning moment -M_z (N m)", {}};
  for (std::size_t k = 0; k < c.loads.size(); ++k)
    panel.series.push_back(series("W = " + fmt(c.loads[k] / 1e3) + " kN", c.alphas, c.moment[k]));
  return panel;
}

ClaimOutcome fig_7_9_slope() {
  const AligningCurves c = aligning_curves();
  const std::size_t i1 = index_of(c.alphas, 1.0);
  std::vector<double> slopes;
  for (const auto& mz : c.moment) slopes.push_back(mz[i1] / (c.alphas[i1] * kDeg));
  bool ok = true;
  for (std::size_t k = 1; k < slopes.size(); ++k) ok = ok && slopes[k] > slopes[k - 1];
  return {"-Mz/alpha at 1 deg = " + fmt_list(slopes) + " N m/rad at W = 2-10 kN",
          "the initial slope of the aligning moment rises with load (section 7.3)", ok, {aligning_panel(c)}};
}

ClaimOutcome fig_7_9_peak() {
  const AligningCurves c = aligning_curves();
  bool ok = true;
  std::string detail;
  for (std::size_t k = 0; k < c.loads.size(); ++k) {
    const auto& mz = c.moment[k];
    const std::size_t peak = static_cast<std::size_t>(std::max_element(mz.begin(), mz.end()) - mz.begin());
    const bool interior = peak > 0 && peak + 1 < mz.size();
    const double fall = mz[peak] > 0.0 ? (mz[peak] - mz.back()) / mz[peak] : 0.0;
    ok = ok && interior && fall >= 0.05;
    detail += (detail.empty() ? "" : "; ") + fmt(c.loads[k] / 1e3) + " kN: peak " + fmt(mz[peak]) + " N m at " +
              fmt(c.alphas[peak]) + " deg, " + fmt(fall * 100.0, 2) + " % lower at 45 deg";
  }
  return {detail, "at every load 2-10 kN the aligning moment peaks inside 0-45 deg and falls after it (section 7.3)", ok,
          {aligning_panel(c)}};
}

ClaimOutcome fig_7_10() {
  const AligningCurves c = aligning_curves();
  const std::size_t i1 = index_of(c.alphas, 1.0);
  std::vector<double> trails;
  for (std::size_t k = 0; k < c.loads.size(); ++k) trails.push_back(c.moment[k][i1] / c.fy[k][i1]);
  bool ok = true;
  for (std::size_t k = 1; k < trails.size(); ++k) ok = ok && trails[k] < trails[k - 1];
  PlotPanel panel{"Aligning moment against lateral force by load, spoke model, loam (Fig. 7.10), s = 0", "F_y (kN)",
                  "aligning moment -M_z (N m)", {}};
  for (std::size_t k = 0; k < c.loads.size(); ++k)
    panel.series.push_back(series("W = " + fmt(c.loads[k] / 1e3) + " kN", c.fy[k], c.moment[k], 1e-3));
  std::vector<double> trails_mm;
  for (double t : trails) trails_mm.push_back(t * 1e3);
  return {"trail -Mz/Fy at 1 deg = " + fmt_list(trails_mm, 3) + " mm at W = 2-10 kN",
          "the initial slope of -Mz against Fy (the trail) falls with load (section 7.3)", ok, {panel}};
}

// Fy where the curve of (Fx, Fy) points, ordered by slip, first crosses Fx = target: scanning up
// in slip for a traction target (> 0), down for a braking target (< 0). NaN if it never does.
double fy_at_fx(const std::vector<std::pair<double, double>>& curve, double target) {
  const std::size_t n = curve.size();
  for (std::size_t k = 1; k < n; ++k) {
    const std::size_t i = target > 0.0 ? k : n - k;  // the later point of the pair in scan order
    const std::size_t j = target > 0.0 ? k - 1 : n - k - 1;
    const double a = curve[j].first, b = curve[i].first;
    if ((a - target) * (b - target) <= 0.0 && a != b) {
      const double t = (target - a) / (b - a);
      return curve[j].second + t * (curve[i].second - curve[j].second);
    }
  }
  return std::nan("");
}

ClaimOutcome fig_7_15() {
  const auto m = spoke_on(loam());
  const std::vector<double> alphas = {2.0, 5.0, 10.0, 15.0, 20.0, 30.0};
  const std::vector<double> slips = range(-0.9, 0.9, 0.05);
  PlotPanel panel{"Friction ellipse, spoke model, loam, W = 5.2 kN (Fig. 7.15): solid iso-slip-angle, dashed iso-slip",
                  "longitudinal force F_x (kN), braking < 0 < traction", "lateral force F_y (kN)", {}};
  std::vector<std::vector<std::pair<double, double>>> curves;  // [alpha]: (Fx, Fy) in slip order, N
  for (double a : alphas) {
    std::vector<std::pair<double, double>> c;
    for (double s : slips) {
      const Point p = evaluate(*m, s, a * kDeg, 5200.0);
      c.push_back({p.fx, p.fy});
    }
    curves.push_back(c);
  }
  bool ok = true;
  std::string detail, violation;
  for (std::size_t k = 0; k < alphas.size(); ++k) {
    PlotSeries iso{"alpha = " + fmt(alphas[k]) + " deg", {}, false};
    double fx_max = 0.0, fx_min = 0.0;
    for (const auto& [fx, fy] : curves[k]) {
      iso.points.push_back({fx * 1e-3, fy * 1e-3});
      fx_max = std::max(fx_max, fx);
      fx_min = std::min(fx_min, fx);
    }
    panel.series.push_back(iso);
    const double reach = std::min(fx_max, -fx_min);  // the |Fx| both traction and braking reach
    if (!(reach > 0.0)) {
      if (ok) violation = "no common |Fx| at alpha = " + fmt(alphas[k]) + " deg";
      ok = false;
      continue;
    }
    for (double f : {0.25, 0.5, 0.75}) {
      const double level = f * reach;
      const double fd = fy_at_fx(curves[k], level), fb = fy_at_fx(curves[k], -level);
      if (!(fb > fd) && ok) {
        ok = false;
        violation = "not at alpha = " + fmt(alphas[k]) + " deg, |Fx| = " + fmt(level) + " N: braking " + fmt(fb) +
                    ", traction " + fmt(fd) + " N";
      }
      if (alphas[k] == 10.0 && f == 0.5)
        detail = "at alpha = 10 deg, |Fx| = " + fmt(level) + " N: Fy braking " + fmt(fb) + " N, traction " + fmt(fd) + " N";
    }
  }
  for (double s : {-0.6, -0.3, -0.1, 0.0, 0.1, 0.3, 0.6}) {
    const std::size_t i = index_of(slips, s);
    PlotSeries iso{"s = " + fmt(s * 100.0) + " %", {}, true};
    for (std::size_t k = 0; k < alphas.size(); ++k) iso.points.push_back({curves[k][i].first * 1e-3, curves[k][i].second * 1e-3});
    panel.series.push_back(iso);
  }
  return {detail + (ok ? "" : "; " + violation),
          "braking gives more Fy than traction at equal |Fx| (25, 50, 75 % of the |Fx| both reach), alpha 2-30 deg (section 7.4)",
          ok, {panel}};
}

// A curve y(x) per parameter value of a spoke model evaluation, checked to rise (or fall) along x
// at every parameter value; optionally also concave (each step adds less than the one before).
struct CurveCheck {
  bool ok = true;
  std::string violation;
  void need(bool holds, const std::string& what) {
    if (!holds && ok) {
      ok = false;
      violation = what;
    }
  }
};

ClaimOutcome fig_7_5() {
  const auto m = spoke_on(loam());
  const std::vector<double> alphas = range(0.0, 30.0, 2.5);
  PlotPanel panel{"Lateral force against slip angle by slip, spoke model, loam (Fig. 7.5), W = 5.2 kN", "slip angle (deg)",
                  "F_y (kN)", {}};
  CurveCheck c;
  std::vector<double> at30;
  for (double s : {0.05, 0.1, 0.3}) {
    std::vector<double> y;
    for (double a : alphas) y.push_back(fy_of(*m, s, a * kDeg, 5200.0));
    for (std::size_t i = 1; i < y.size(); ++i)
      c.need(y[i] > y[i - 1], "not rising at s = " + fmt(s) + ", alpha = " + fmt(alphas[i]) + " deg");
    for (std::size_t i = 2; i < y.size(); ++i)
      c.need(y[i] - y[i - 1] < y[i - 1] - y[i - 2], "not saturating at s = " + fmt(s) + ", alpha = " + fmt(alphas[i]) + " deg");
    at30.push_back(y.back());
    panel.series.push_back(series("s = " + fmt(s * 100.0) + " %", alphas, y, 1.0, 1e-3));
  }
  return {"Fy(30 deg) = " + fmt_list(at30) + " N at s = 5, 10, 30 %" + (c.ok ? "" : "; " + c.violation),
          "Fy rises with slip angle in a saturating (exponential-like) way over 0-30 deg (section 7.3)", c.ok, {panel}};
}

ClaimOutcome fig_7_6() {
  const auto m = spoke_on(loam());
  const std::vector<double> alphas = range(0.0, 30.0, 5.0);
  PlotPanel panel{"Longitudinal force against slip angle by slip, spoke model, loam (Fig. 7.6), W = 5.2 kN",
                  "slip angle (deg)", "F_x (kN)", {}};
  CurveCheck c;
  std::vector<double> drop;
  for (double s : {0.05, 0.1, 0.2, 0.3}) {
    std::vector<double> y;
    for (double a : alphas) y.push_back(fx_of(*m, s, a * kDeg, 5200.0));
    for (std::size_t i = 1; i < y.size(); ++i)
      c.need(y[i] < y[i - 1], "not falling at s = " + fmt(s) + ", alpha " + fmt(alphas[i - 1]) + " -> " + fmt(alphas[i]) + " deg");
    drop.push_back(y.front() - y.back());
    panel.series.push_back(series("s = " + fmt(s * 100.0) + " %", alphas, y, 1.0, 1e-3));
  }
  return {"Fx(0 deg) - Fx(30 deg) = " + fmt_list(drop) + " N at s = 5, 10, 20, 30 %" + (c.ok ? "" : "; " + c.violation),
          "Fx falls as the slip angle grows, 0-30 deg, at every slip 5-30 % (section 7.3)", c.ok, {panel}};
}

ClaimOutcome fig_7_11() {
  const auto m = spoke_on(loam());
  const std::vector<double> slips = {0.0, 0.1, 0.2, 0.3, 0.5, 0.8};
  PlotPanel panel{"Lateral force against slip by slip angle, spoke model, loam (Fig. 7.11), W = 5.2 kN", "slip s (%)",
                  "F_y (kN)", {}};
  CurveCheck c;
  std::vector<double> at0;
  for (double a : {5.0, 10.0, 20.0}) {
    std::vector<double> y;
    for (double s : slips) y.push_back(fy_of(*m, s, a * kDeg, 5200.0));
    for (std::size_t i = 1; i < y.size(); ++i)
      c.need(y[i] < y[i - 1], "not falling at alpha = " + fmt(a) + " deg, s " + fmt(slips[i - 1]) + " -> " + fmt(slips[i]) +
                                  ": " + fmt(y[i - 1]) + " -> " + fmt(y[i]) + " N");
    at0.push_back(y.front());
    panel.series.push_back(series("alpha = " + fmt(a) + " deg", slips, y, 100.0, 1e-3));
  }
  return {"Fy(s = 0) = " + fmt_list(at0) + " N at alpha = 5, 10, 20 deg" + (c.ok ? "" : "; " + c.violation),
          "Fy falls as wheel slip grows from 0 to 80 % at every slip angle (section 7.4)", c.ok, {panel}};
}

ClaimOutcome fig_7_13() {
  const auto m = spoke_on(loam());
  const std::vector<double> slips = range(0.0, 0.6, 0.05);
  PlotPanel panel{"Longitudinal force against slip by load, spoke model, loam (Fig. 7.13), alpha = 0", "slip s (%)",
                  "F_x (kN)", {}};
  std::vector<double> slopes;
  for (double w : kCarpetLoads_N) {
    std::vector<double> y;
    for (double s : slips) y.push_back(fx_of(*m, s, 0.0, w));
    slopes.push_back((y[index_of(slips, 0.2)] - y[index_of(slips, 0.1)]) / 0.1);
    panel.series.push_back(series("W = " + fmt(w / 1e3) + " kN", slips, y, 100.0, 1e-3));
  }
  bool ok = true;
  for (std::size_t k = 1; k < slopes.size(); ++k) ok = ok && slopes[k] > slopes[k - 1];
  return {"dFx/ds over s = 10-20 % = " + fmt_list(slopes) + " N at W = 2-10 kN",
          "the slope of Fx against slip rises with load (section 7.4)", ok, {panel}};
}

ClaimOutcome fig_7_1() {
  const auto m = spoke_on(loam());
  const std::vector<double> loads = {2e3, 4e3, 6e3, 8e3, 10e3, 12e3};
  std::vector<double> z, dr;
  CurveCheck c;
  for (double w : loads) {
    const std::optional<ContactProfile> p = contact_profile(*m, {0.0, 0.0, w, 1.0}, true);
    if (!p) throw std::runtime_error("spoke model gives no static profile");
    if (p->forces.status != tyre::SolveStatus::ok)
      throw std::runtime_error("solver status " + std::string(tyre::to_string(p->forces.status)) + " at W = " + fmt(w) + " N");
    double zmax = 0.0, drmax = 0.0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < p->spokes.size(); ++i) {
      if (p->spokes[i].sinkage_m > zmax) at = i;
      zmax = std::max(zmax, p->spokes[i].sinkage_m);
      drmax = std::max(drmax, p->spokes[i].radial_deflection_m);
    }
    const std::size_t n = p->spokes.size();
    // The deepest spoke is one of the middle two (the spokes sit at +-(k + 1/2) spacing).
    c.need(n >= 2 && (at == n / 2 || at + 1 == n / 2), "sinkage not deepest at the centre at W = " + fmt(w) + " N");
    z.push_back(zmax);
    dr.push_back(drmax);
  }
  for (std::size_t i = 1; i < loads.size(); ++i) {
    c.need(z[i] > z[i - 1], "sinkage not rising at W = " + fmt(loads[i]) + " N");
    c.need(dr[i] > dr[i - 1], "deflection not rising at W = " + fmt(loads[i]) + " N");
  }
  PlotPanel panel{"Static tyre on the loam (Fig. 7.1): largest sinkage and radial deflection against load", "load W (kN)",
                  "(mm)", {series("sinkage", loads, z, 1e-3, 1e3), series("radial deflection", loads, dr, 1e-3, 1e3)}};
  std::vector<double> zmm, drmm;
  for (double v : z) zmm.push_back(v * 1e3);
  for (double v : dr) drmm.push_back(v * 1e3);
  return {"sinkage " + fmt_list(zmm, 3) + " mm, deflection " + fmt_list(drmm, 3) + " mm at W = 2-12 kN" + (c.ok ? "" : "; " + c.violation),
          "static tyre: sinkage and radial deflection deepest at the centre, both rising with load (section 7.2)", c.ok, {panel}};
}

// The simple model (chapter 3) on the loam, rolling at s = 0: sinkage and rolling resistance
// against load (Figs. 6.5 and 6.7).
ClaimOutcome simple_against_load(bool rolling_resistance) {
  const auto m = make_model("simple", front_tyre(), loam());
  const std::vector<double> loads = range(1e3, 10e3, 1e3);
  std::vector<double> y;
  for (double w : loads) {
    const Point p = evaluate(*m, 0.0, 0.0, w);
    const std::optional<double>& v = rolling_resistance ? p.all.rolling_resistance_N : p.all.sinkage_m;
    if (!v) throw std::runtime_error(std::string("simple gives no ") + (rolling_resistance ? "rolling resistance" : "sinkage"));
    y.push_back(*v);
  }
  CurveCheck c;
  for (std::size_t i = 1; i < y.size(); ++i) c.need(y[i] > y[i - 1], "not rising at W = " + fmt(loads[i]) + " N");
  if (!rolling_resistance)
    for (std::size_t i = 2; i < y.size(); ++i)
      c.need(y[i] - y[i - 1] < y[i - 1] - y[i - 2], "slope not falling at W = " + fmt(loads[i]) + " N");
  PlotPanel panel{rolling_resistance ? "Rolling resistance against load, simple model, loam (Fig. 6.7), s = 0"
                                     : "Sinkage against load, simple model, loam (Fig. 6.5), s = 0",
                  "load W (kN)", rolling_resistance ? "rolling resistance (N)" : "sinkage (mm)",
                  {series("simple model", loads, y, 1e-3, rolling_resistance ? 1.0 : 1e3)}};
  const std::size_t i5 = index_of(loads, 5e3);
  return {rolling_resistance ? "RR = " + fmt(y.front()) + ", " + fmt(y[i5]) + ", " + fmt(y.back()) + " N at 1, 5, 10 kN" + (c.ok ? "" : "; " + c.violation)
                             : "sinkage = " + fmt(y.front() * 1e3, 3) + ", " + fmt(y[i5] * 1e3, 3) + ", " + fmt(y.back() * 1e3, 3) +
                                   " mm at 1, 5, 10 kN" + (c.ok ? "" : "; " + c.violation),
          rolling_resistance ? "rolling resistance rises with load (section 6.2)"
                             : "sinkage rises with load, its slope falling (section 6.2)",
          c.ok, {panel}};
}
ClaimOutcome fig_6_5() { return simple_against_load(false); }
ClaimOutcome fig_6_7() { return simple_against_load(true); }

// Section 5.6 (2): with the soil made infinitely stiff the spoke model becomes the on-road spoke
// model: moduli x 1e6, no cohesion, tan(phi) = mu and K = 1e-6 m against dry concrete.
ClaimOutcome spoke_stiff_soil_limit() {
  const double mu = concrete().friction_coefficient;
  tyre::Soil stiff = loam();
  stiff.cohesive_modulus *= 1e6;
  stiff.frictional_modulus *= 1e6;
  stiff.cohesion_Pa = stiff.adhesion_Pa = 0.0;
  stiff.friction_angle_rad = stiff.rubber_friction_angle_rad = std::atan(mu);
  stiff.shear_deformation_modulus_m = 1e-6;
  const auto soft = spoke_on(stiff), hard = spoke_on(concrete());
  WorstError err;
  for (double s : {-0.3, 0.05, 0.2}) {
    for (double a : {2.0, 10.0}) {
      const Point ps = evaluate(*soft, s, a * kDeg, 5200.0), ph = evaluate(*hard, s, a * kDeg, 5200.0);
      const double scale = std::max(std::abs(ph.fx), std::abs(ph.fy));
      const std::string at = "s = " + fmt(s) + ", alpha = " + fmt(a) + " deg";
      err.add(std::max(std::abs(ps.fx - ph.fx), std::abs(ps.fy - ph.fy)) / scale, at);
      if (ps.all.contact_length_m && ph.all.contact_length_m)
        err.add(std::abs(*ps.all.contact_length_m - *ph.all.contact_length_m) / *ph.all.contact_length_m, "contact length, " + at);
    }
  }
  return {err.text("max difference / larger force"), "the spoke model on dry concrete (mu " + fmt(mu) + "): Fx, Fy, contact length",
          err.value <= 0.02, {}};
}

// ---------------------------------------------------------------------------------------------
// The spoke tyre on hard ground (dry concrete) against its own data: section 5 chose K1..K7 to
// match its hard-ground behaviour.

struct HardLoadSweep {
  std::vector<double> loads;
  std::vector<double> deflection;      // hub drop on the plane = largest radial spoke deflection
  std::vector<double> contact_length;  // from the model
};
HardLoadSweep hard_load_sweep() {
  const auto m = spoke_on(concrete());
  HardLoadSweep h{{1e3, 2e3, 3e3, 4e3, 5.2e3, 6e3, 8e3, 10e3}, {}, {}};
  for (double w : h.loads) {
    const std::optional<ContactProfile> p = contact_profile(*m, {0.0, 0.0, w, 1.0}, false);
    if (!p) throw std::runtime_error("spoke model gives no contact profile");
    if (p->forces.status != tyre::SolveStatus::ok)
      throw std::runtime_error("solver status " + std::string(tyre::to_string(p->forces.status)) + " at W = " + fmt(w) + " N");
    double dr = 0.0;
    for (const tyre::SpokeSample& s : p->spokes) dr = std::max(dr, s.radial_deflection_m);
    h.deflection.push_back(dr);
    if (!p->forces.contact_length_m) throw std::runtime_error("spoke model gives no contact length");
    h.contact_length.push_back(*p->forces.contact_length_m);
  }
  return h;
}

ClaimOutcome hard_deflection() {
  const HardLoadSweep h = hard_load_sweep();
  const double d = h.deflection[index_of(h.loads, 5.2e3)], expected = front_tyre().deflection_m;
  PlotPanel panel{"Load against deflection, spoke model on dry concrete, free rolling", "deflection (mm)", "load W (kN)",
                  {series("spoke model", h.deflection, h.loads, 1e3, 1e-3),
                   {"tyre file: " + fmt(expected * 1e3) + " mm at 5.2 kN", {{expected * 1e3, 5.2}}, false}}};
  return {fmt(d * 1e3, 3) + " mm at 5.2 kN (" + fmt(h.deflection.front() * 1e3, 3) + "-" + fmt(h.deflection.back() * 1e3, 3) +
              " mm over 1-10 kN)",
          fmt(expected * 1e3, 3) + " mm (tyre file's deflection)", std::abs(d - expected) <= 0.10 * expected, {panel}};
}

ClaimOutcome hard_contact_length() {
  const HardLoadSweep h = hard_load_sweep();
  const double l = h.contact_length[index_of(h.loads, 5.2e3)], expected = front_tyre().contact_length_m;
  PlotPanel panel{"Contact length against load, spoke model on dry concrete, free rolling (Fig. 6.39)", "load W (kN)",
                  "contact length (m)",
                  {series("spoke model", h.loads, h.contact_length, 1e-3), {"Table 4.1: 0.36 m at 5.2 kN", {{5.2, expected}}, false}}};
  return {fmt(l, 3) + " m at 5.2 kN", fmt(expected, 3) + " m (Table 4.1 l)", std::abs(l - expected) <= 0.15 * expected, {panel}};
}

ClaimOutcome hard_cornering_stiffness() {
  const auto m = spoke_on(concrete());
  const tyre::TyreSpec& t = front_tyre();
  const double expected = t.lateral_stiffness_N_per_m3 * t.contact_width_m * t.contact_length_m * t.contact_length_m / 2.0;
  const double a = 0.5 * kDeg;
  const double measured = (fy_of(*m, 0.0, a, 5200.0) - fy_of(*m, 0.0, -a, 5200.0)) / (2.0 * a);
  const std::vector<double> alphas = range(0.0, 6.0, 0.5);
  std::vector<double> fy, line;
  for (double x : alphas) {
    fy.push_back(fy_of(*m, 0.0, x * kDeg, 5200.0));
    line.push_back(expected * x * kDeg);
  }
  PlotPanel panel{"Lateral force at small slip angles, spoke model on dry concrete, s = 0, W = 5.2 kN", "slip angle (deg)",
                  "F_y (kN)",
                  {series("spoke model", alphas, fy, 1.0, 1e-3), series("C'y b l^2/2 alpha (extended model)", alphas, line, 1.0, 1e-3, true)}};
  return {fmt(measured / 1e3) + " kN/rad (+-0.5 deg)", fmt(expected / 1e3) + " kN/rad (C'y b l^2/2, Table 4.1)",
          std::abs(measured - expected) <= 0.25 * expected, {panel}};
}

ClaimOutcome hard_lateral_saturation() {
  const auto m = spoke_on(concrete());
  const std::vector<double> alphas = range(0.0, 45.0, 1.0);
  std::vector<double> fy;
  for (double a : alphas) fy.push_back(fy_of(*m, 0.0, a * kDeg, 5200.0));
  const std::size_t i30 = index_of(alphas, 30.0);
  const std::size_t peak = static_cast<std::size_t>(std::max_element(fy.begin(), fy.begin() + i30 + 1) - fy.begin());
  const bool has_peak = peak < i30 && fy[peak] > fy[i30];
  double a90 = std::nan("");
  for (std::size_t i = 0; i <= i30; ++i)
    if (fy[i] >= 0.9 * fy[i30]) {
      a90 = alphas[i];
      break;
    }
  const bool ok = (has_peak && alphas[peak] >= 8.0 && alphas[peak] <= 25.0) || (a90 >= 8.0 && a90 <= 25.0);
  PlotPanel panel{"Lateral force against slip angle, spoke model on dry concrete, s = 0, W = 5.2 kN", "slip angle (deg)",
                  "F_y / W", {series("spoke model", alphas, fy, 1.0, 1.0 / 5200.0)}};
  return {(has_peak ? "peak " + fmt(fy[peak]) + " N at " + fmt(alphas[peak]) + " deg; " : std::string("no peak below 30 deg; ")) +
              "90 % of Fy(30 deg) = " + fmt(fy[i30]) + " N reached at " + fmt(a90) + " deg",
          "a peak, or 90 % of the 30 deg value, reached between 8 and 25 deg (road tractor tyres peak near 15-17 deg)", ok,
          {panel}};
}

// ---------------------------------------------------------------------------------------------
// The tractor: the shipped default tractor with its default tyres (default-2wd; default-mfwd with
// the front drive engaged) on the Table 4.1 loam, in the straight constant pull that the vehicle
// tests share (scenarios/steady_pull.h: 15 s from 1 m/s, the last 2 s averaged). The oracles are
// the tractor's tyre models made through the registry from its tyre files and evaluated alone at
// the wheel loads the vehicle measured, never through the vehicle.

struct PullSweep {
  std::vector<double> pulls_N;
  std::vector<SteadyPull> two_wd, mfwd;
};

const TractorWithTyres& tractor_2wd() {
  static const TractorWithTyres t = load_tractor_with_tyres("default-2wd");
  return t;
}

// Pulls from light work to near the 2WD tractor's limit on the loam (it stalls a little above
// 10 kN, its rear wheels spinning): five runs per drive, about 50 ms each with the mapped tyres.
const PullSweep& pull_sweep() {
  static const PullSweep sweep = [] {
    PullSweep s;
    s.pulls_N = {2e3, 4e3, 6e3, 8e3, 9e3};
    const TractorWithTyres mfwd = load_tractor_with_tyres("default-mfwd");
    for (double pull : s.pulls_N) {
      SteadyPullCase c;
      c.pull_N = pull;
      const TractorWithTyres& two = tractor_2wd();
      s.two_wd.push_back(run_steady_pull(two.tractor, two.front_tyre, two.rear_tyre, loam(), c));
      c.front_drive = true;
      s.mfwd.push_back(run_steady_pull(mfwd.tractor, mfwd.front_tyre, mfwd.rear_tyre, loam(), c));
    }
    return s;
  }();
  return sweep;
}

std::unique_ptr<tyre::TyreModel> axle_model(const vehicle::AxleSpec& axle, const tyre::TyreSpec& tyre) {
  return make_model(vehicle::tyre_model_of(axle).name, tyre, loam());
}

double axle_torque_of(const tyre::TyreModel& m, double s, double w) {
  const Point p = evaluate(m, s, 0.0, w);
  if (!p.all.axle_torque_Nm) throw std::runtime_error(std::string(m.name()) + " gives no axle torque");
  return *p.all.axle_torque_Nm;
}

// The slip at which the model's axle torque at load w is `torque` (it rises with slip).
double slip_for_torque(const tyre::TyreModel& m, double w, double torque, double lo, double hi) {
  const tyre::RootResult r = tyre::bisect([&](double s) { return axle_torque_of(m, s, w) - torque; }, lo, hi, 1e-10, 200);
  if (!r.converged) throw std::runtime_error("no slip gives an axle torque of " + fmt(torque) + " N m");
  return r.x;
}

ClaimOutcome tractor_wheel_balance() {
  const std::size_t k6 = index_of(pull_sweep().pulls_N, 6e3);
  const SteadyPull& m = pull_sweep().two_wd[k6];
  if (!m.completed) throw std::runtime_error("the 6 kN pull did not run to its end");
  const TractorWithTyres& t = tractor_2wd();
  const auto front = axle_model(t.tractor.front, t.front_tyre);
  const auto rear = axle_model(t.tractor.rear, t.rear_tyre);
  auto mean = [&](vehicle::Axle a, double SteadyWheel::*q) {
    return 0.5 * (m.wheel[left_wheel(a)].*q + m.wheel[right_wheel(a)].*q);
  };
  // Towed front wheels: where their model's axle torque vanishes, its net Fx is about minus its
  // compaction resistance.
  constexpr vehicle::Axle kFront = vehicle::Axle::front, kRear = vehicle::Axle::rear;
  const double wf = mean(kFront, &SteadyWheel::fz_N), sf = mean(kFront, &SteadyWheel::slip),
               fxf = mean(kFront, &SteadyWheel::fx_N);
  const double s0 = slip_for_torque(*front, wf, 0.0, -0.2, 0.2);
  const Point p0 = evaluate(*front, s0, 0.0, wf);
  const double rc = p0.all.rolling_resistance_N.value_or(0.0);
  const double towed_torque = mean(kFront, &SteadyWheel::drive_torque_Nm);
  // Driven rear wheels: the slip at which their model's axle torque is what the driveline gave
  // them, and the model's net Fx there.
  const double wr = mean(kRear, &SteadyWheel::fz_N), sr = mean(kRear, &SteadyWheel::slip),
               fxr = mean(kRear, &SteadyWheel::fx_N);
  const double tr = mean(kRear, &SteadyWheel::drive_torque_Nm);
  const double s_t = slip_for_torque(*rear, wr, tr, 0.0, 0.95);
  const double fx_t = fx_of(*rear, s_t, 0.0, wr);
  // The vehicle applies its model's net Fx (the map's error: 2 % + 2 N); that net drag is the
  // compaction resistance within 10 % (the spoke's tangential forces at zero torque do not cancel
  // exactly over a 35 deg patch: docs/models.md 10.6, SpokeAxleTorque.*).
  const bool ok = std::abs(fxf - p0.fx) <= 0.02 * std::abs(p0.fx) + 2.0 && std::abs(p0.fx + rc) <= 0.10 * rc &&
                  std::abs(sf - s0) <= 0.005 &&
                  std::abs(sr - s_t) <= 0.03 * s_t && std::abs(fxr - fx_t) <= 0.02 * fx_t;

  const std::vector<double> slips = range(-0.05, 0.5, 0.01);
  std::vector<double> fx_front, fx_rear, tq_front, tq_rear, drag;
  for (double s : slips) {
    fx_front.push_back(fx_of(*front, s, 0.0, wf));
    fx_rear.push_back(fx_of(*rear, s, 0.0, wr));
    tq_front.push_back(axle_torque_of(*front, s, wf));
    tq_rear.push_back(axle_torque_of(*rear, s, wr));
    drag.push_back(-rc);
  }
  auto point = [](std::string title, double x, double y, int lt) {
    return PlotSeries{std::move(title), {{x, y}}, false, lt};
  };
  const std::string front_name = std::string(front->name()) + " model, front at " + fmt(wf / 1e3, 3) + " kN";
  const std::string rear_name = std::string(rear->name()) + " model, rear at " + fmt(wr / 1e3, 3) + " kN";
  auto curve = [&](std::string title, const std::vector<double>& y, double ys, int lt, bool dashed = false) {
    PlotSeries p = series(std::move(title), slips, y, 100.0, ys, dashed);
    p.line_type = lt;
    return p;
  };
  PlotPanel forces{"Net Fx against slip: tyre models alone, and the tractor (2WD, 6 kN pull, loam)",
                   "slip s (%)", "net F_x (kN)",
                   {curve(front_name, fx_front, 1e-3, 1), curve("front -R_c (at zero torque)", drag, 1e-3, 1, true),
                    curve(rear_name, fx_rear, 1e-3, 2), point("tractor, towed front wheel", sf * 100.0, fxf / 1e3, 3),
                    point("tractor, driven rear wheel", sr * 100.0, fxr / 1e3, 4)}};
  PlotPanel torques{"Axle torque against slip: tyre models alone, and the tractor", "slip s (%)",
                    "axle torque (kN m)",
                    {curve(front_name, tq_front, 1e-3, 1), curve(rear_name, tq_rear, 1e-3, 2),
                     point("tractor, towed front wheel", sf * 100.0, towed_torque / 1e3, 3),
                     point("tractor, driven rear wheel", sr * 100.0, tr / 1e3, 4)}};
  return {"towed front: s = " + fmt(sf, 3) + ", axle torque " + fmt(towed_torque, 3) + " N m, Fx = " + fmt(fxf) +
              " N; driven rear: s = " + fmt(sr) + ", axle torque " + fmt(tr) + " N m, Fx = " + fmt(fxr) + " N",
          "towed: the front model's zero-torque slip s0 = " + fmt(s0, 3) + ", Fx = -R_c = " + fmt(-rc) +
              " N (the model's net Fx there " + fmt(p0.fx) + " N); driven: the rear model gives that torque at s = " +
              fmt(s_t) + ", Fx = " + fmt(fx_t) + " N",
          ok,
          {forces, torques}};
}

ClaimOutcome tractor_drawbar_pull() {
  const PullSweep& sw = pull_sweep();
  std::vector<double> s2, s4, s4_front, kn;
  bool ok = true;
  std::string violation;
  for (std::size_t k = 0; k < sw.pulls_N.size(); ++k) {
    const SteadyPull &a = sw.two_wd[k], &b = sw.mfwd[k];
    // Below the stall: every run steady and moving (a stalled tractor stands with its wheels spinning).
    for (const SteadyPull* r : {&a, &b})
      if (!r->completed || r->speed_mps < 0.1) {
        ok = false;
        violation += "; stalled or stopped at " + fmt(sw.pulls_N[k] / 1e3) + " kN";
      }
    s2.push_back(a.rear_slip());
    s4.push_back(b.rear_slip());
    s4_front.push_back(b.front_slip());
    kn.push_back(sw.pulls_N[k] / 1e3);
    if (!(b.rear_slip() < a.rear_slip())) {
      ok = false;
      violation += "; MFWD not lower at " + fmt(kn.back()) + " kN";
    }
    if (k > 0 && !(a.rear_slip() > s2[k - 1] && b.rear_slip() > s4[k - 1])) {
      ok = false;
      violation += "; slip not rising from " + fmt(kn[k - 1]) + " to " + fmt(kn.back()) + " kN";
    }
  }
  auto against_slip = [&](std::string title, const std::vector<double>& slip, int lt, bool dashed) {
    PlotSeries p = series(std::move(title), slip, kn, 100.0, 1.0, dashed);
    p.line_type = lt;
    return p;
  };
  PlotPanel panel{"Drawbar pull against wheel slip, default tractor and tyres on the Table 4.1 loam, 3rd gear",
                  "wheel slip s (%)", "drawbar pull (kN)",
                  {against_slip("2WD, rear wheels", s2, 1, false), against_slip("MFWD (lead 1.03), rear wheels", s4, 2, false),
                   against_slip("MFWD (lead 1.03), front wheels", s4_front, 2, true)}};
  return {"rear slip at " + fmt_list(kn) + " kN: 2WD " + fmt_list(s2, 3) + "; MFWD " + fmt_list(s4, 3) + " (front " +
              fmt_list(s4_front, 3) + ")" + violation,
          "MFWD rear slip below 2WD's at every pull; rear slip rising strictly with pull for both; every run steady "
          "and moving (below the stall)",
          ok,
          {panel}};
}

// ---------------------------------------------------------------------------------------------

using S = ClaimSection;

const std::vector<Claim> kClaims = {
    // Tyre closed forms
    {"soil-bekker", S::tyre_closed_forms, "eq. 3.2 / 2.18", "Bekker pressure-sinkage and its inverse (soil library)",
     "1e-12 relative (rounding)", &bekker_pressure_sinkage},
    {"soil-janosi", S::tyre_closed_forms, "eq. 2.15 / 2.16", "Janosi-Hanamoto shear stress with the Mohr-Coulomb strength",
     "1e-12 relative (rounding)", &janosi_shear},
    {"grecenko-closed-form", S::tyre_closed_forms, "eq. 2.29-2.34",
     "Grecenko's model is the closed form of a rigid tyre on shearing soil, traction and braking, 0-40 deg",
     "1e-9 of the resultant (closed form against closed form)", &grecenko_closed_form_claim},
    {"grecenko-equivalence", S::tyre_closed_forms, "eq. 2.35-2.37", "principle of equivalence: Fx against s is Fy against tan(alpha)",
     "1e-12 relative", &grecenko_equivalence},
    {"extended-stiff-tyre", S::tyre_closed_forms, "section 4.4, eq. 2.29-2.34",
     "as C'x, C'y grow without bound the extended model becomes Grecenko's", "0.5 % of the resultant", &extended_stiff_limit},
    {"extended-initial-slopes", S::tyre_closed_forms, "eq. 4.12-4.14",
     "initial slopes of the extended model are C' b l^2/2 (the seed drops the 1/2; docs/models.md)", "0.1 %",
     &extended_initial_slopes},
    {"jurkat-brady-road", S::tyre_closed_forms, "eq. 2.49-2.53",
     "on a hard road Jurkat-Brady is the road model of eq. 2.50-2.53", "1e-9 W", &jurkat_brady_road},
    {"jurkat-brady-dugoff", S::tyre_closed_forms, "section 2.1.3.3, 8.1 (7)",
     "on a hard road with C'x = C'y Jurkat-Brady is Dugoff's closed form", "1e-9 W", &jurkat_brady_dugoff},
    {"empirical-ellipse", S::tyre_closed_forms, "eq. 2.1, 2.2, 2.11", "empirical model: exponential laws combined by the friction ellipse",
     "1e-12 W (the same formulas)", &empirical_ellipse},
    {"empirical-locked", S::tyre_closed_forms, "eq. 2.12", "empirical model, locked wheel: the ellipse resultant against the sliding",
     "1e-12 W", &empirical_locked},
    {"empirical-krick", S::tyre_closed_forms, "eq. 2.10", "empirical model with Krick's linear law", "1e-12 W", &empirical_krick},
    {"empirical-mobility", S::tyre_closed_forms, "eq. 2.3, 2.5-2.9",
     "mobility number and the Gee-Clough and McAllister fits, applied at the operating load", "1e-12 W", &empirical_mobility_fits},
    {"schwanghart-stiff-tread", S::tyre_closed_forms, "section 2.1.3.2",
     "Schwanghart with a rigid tread, constant pressure and no sidewall is Grecenko at s = 0", "0.5 %", &schwanghart_stiff_limit},
    {"spoke-stiff-soil", S::tyre_closed_forms, "section 5.6 (2), 8.1 (15)",
     "spoke model: an infinitely stiff soil gives the on-road (hard-surface) spoke model", "2 % of the larger force",
     &spoke_stiff_soil_limit},
    // Tyre trends
    {"fig-4.5", S::tyre_trends, "Fig. 4.5, 6.8", "extended model: lateral force rises with the tyre stiffness C'",
     "strict order at each of 45 slip angles", &fig_4_5},
    {"fig-4.6", S::tyre_trends, "Fig. 4.6, 6.9", "extended model: longitudinal force rises with the tyre stiffness C'",
     "strict order at each of 50 slips", &fig_4_6},
    {"fig-4.7", S::tyre_trends, "Fig. 4.7", "extended model: lateral force falls as the soil deformation modulus K grows",
     "strict order at each of 45 slip angles", &fig_4_7},
    {"fig-4.8", S::tyre_trends, "Fig. 4.8", "extended model: longitudinal force falls as K grows", "strict order at each of 50 slips",
     &fig_4_8},
    {"fig-4.9-lateral", S::tyre_trends, "Fig. 4.9, 7.11", "extended model: lateral force falls as wheel slip grows",
     "strict order at each of 45 slip angles", &fig_4_9_lateral},
    {"fig-4.9-longitudinal", S::tyre_trends, "Fig. 4.9, 7.6", "extended model: longitudinal force falls as the slip angle grows",
     "strict order at each of 48 slips", &fig_4_9_longitudinal},
    {"fig-6.5", S::tyre_trends, "Fig. 6.5, section 6.2", "simple model: sinkage rises with load at a falling rate",
     "strict rise and strictly falling steps, 1 kN apart", &fig_6_5},
    {"fig-6.7", S::tyre_trends, "Fig. 6.7, section 6.2", "simple model: rolling resistance rises with load",
     "strict rise at each 1 kN step", &fig_6_7},
    {"fig-7.1", S::tyre_trends, "Fig. 7.1, section 7.2", "spoke model, static tyre: sinkage and deflection peak at the centre and grow with load",
     "strict rise at each step of 2 kN", &fig_7_1},
    {"fig-5.14", S::tyre_trends, "Fig. 5.14, 7.7", "spoke model: lateral force rises with slip angle at every load",
     "strict rise at each 2.5 deg step", &fig_5_14},
    {"fig-5.15", S::tyre_trends, "Fig. 5.15, 7.13", "spoke model: longitudinal force rises with slip at every load",
     "strict rise at each 5 % step", &fig_5_15},
    {"fig-6.34", S::tyre_trends, "Fig. 6.34, 6.36; section 6.4",
     "spoke model: longitudinal force rises with soil stiffness K_phi, up to the hard surface", "strict order at 5 slips",
     &fig_6_34},
    {"fig-6.35", S::tyre_trends, "Fig. 6.35, 6.37; section 6.4",
     "spoke model: lateral force rises with soil stiffness K_phi, up to the hard surface", "strict order at 6 slip angles",
     &fig_6_35},
    {"fig-6.36-fx", S::tyre_trends, "Fig. 6.36/6.37; sections 6.4, 5.6(3)",
     "spoke model: hard ground gives more longitudinal force than the loam at equal load and slip", "strict, at 20 points",
     &fig_6_36_fx},
    {"fig-6.37-fy", S::tyre_trends, "Fig. 6.36/6.37; sections 6.4, 5.6(3)",
     "spoke model: hard ground gives more lateral force than the loam at equal load and slip angle", "strict, at 20 points",
     &fig_6_37_fy},
    {"fig-7.3", S::tyre_trends, "Fig. 7.3, section 7.2", "spoke model: lateral force rises with load, more steeply at larger slip angles",
     "strict rise at each 1 kN step; strict order of the mean slopes", &fig_7_3},
    {"lfc-load", S::tyre_trends, "section 2.1 (Schwanghart 1968)",
     "spoke model: the lateral force coefficient falls slightly as the load rises, 1.3-5.2 kN",
     "strict fall at each 1.3 kN step, at most 25 % in all", &lfc_load},
    {"fig-7.4", S::tyre_trends, "Fig. 7.4, section 7.2",
     "spoke model: at constant slip the longitudinal force rises about linearly with load over +-20 % of 5.2 kN",
     "strict rise; every point within 5 % of Fx(5.2 kN) of the chord", &fig_7_4},
    {"fig-7.5", S::tyre_trends, "Fig. 7.5, section 7.3", "spoke model: lateral force rises with slip angle in a saturating way",
     "strict rise and strictly shrinking steps of 2.5 deg", &fig_7_5},
    {"fig-7.6", S::tyre_trends, "Fig. 7.6, section 7.3", "spoke model: longitudinal force falls as the slip angle grows",
     "strict fall at each 5 deg step", &fig_7_6},
    {"fig-7.9-slope", S::tyre_trends, "Fig. 7.9, section 7.3", "spoke model: the aligning moment's initial slope rises with load",
     "strict order over 2-10 kN", &fig_7_9_slope},
    {"fig-7.9-peak", S::tyre_trends, "Fig. 7.9, section 7.3", "spoke model: the aligning moment peaks and then falls with slip angle",
     "peak inside 0-45 deg, at least 5 % lower at 45 deg", &fig_7_9_peak},
    {"fig-7.10", S::tyre_trends, "Fig. 7.10, section 7.3", "spoke model: the initial slope of Mz against Fy (the trail) falls with load",
     "strict order over 2-10 kN", &fig_7_10},
    {"fig-7.11", S::tyre_trends, "Fig. 7.11, section 7.4", "spoke model: lateral force falls as wheel slip grows",
     "strict fall at each step of slip", &fig_7_11},
    {"fig-7.13", S::tyre_trends, "Fig. 7.13, section 7.4", "spoke model: the slope of Fx against slip rises with load",
     "strict order over 2-10 kN", &fig_7_13},
    {"fig-7.15", S::tyre_trends, "Fig. 7.15, section 7.4",
     "spoke model, friction ellipse at 5.2 kN: braking leaves more lateral force than traction at equal |Fx|",
     "strict, at 3 levels of |Fx| and 6 slip angles", &fig_7_15},
    // Hard ground
    {"hard-deflection", S::hard_ground, "section 5.3 (Fig. 5.6); tyre file", "spoke tyre on dry concrete: deflection at 5.2 kN",
     "10 % of the tyre file's deflection", &hard_deflection},
    {"hard-contact-length", S::hard_ground, "Fig. 6.39; Table 4.1", "spoke tyre on dry concrete: contact length at 5.2 kN",
     "15 % of Table 4.1's l", &hard_contact_length},
    {"hard-cornering-stiffness", S::hard_ground, "eq. 4.13/4.14; Table 4.1",
     "spoke tyre on dry concrete: cornering stiffness equals the extended model's", "25 %", &hard_cornering_stiffness},
    {"hard-lateral-saturation", S::hard_ground, "Fig. 5.6, 6.33; section 2.1.1",
     "spoke tyre on dry concrete: Fy saturates or peaks at the slip angles of road tractor tyres", "8-25 deg",
     &hard_lateral_saturation},
    // The tractor
    {"tractor-wheel-balance", S::vehicle, "eq. 4.8; docs/models.md section 1 (force convention)",
     "default tractor, 6 kN pull on the loam: the towed front wheel runs where its model's axle torque vanishes, with "
     "the model's net Fx there, about -R_c; the driven rear wheel has the model's Fx at the slip where the model's axle "
     "torque is the driveline's",
     "towed: Fx within 2 % + 2 N of the model's, that within 10 % of -R_c, slip within 0.005 of s0; driven: slip within "
     "3 %, Fx within 2 % (the tyre map's error and the transients left; tests/vehicle/test_drawbar_pull.cpp)",
     &tractor_wheel_balance},
    {"tractor-drawbar-pull", S::vehicle, "eq. 4.8 (slip); issue 9, item 5 (the seed has no drawbar figure)",
     "default tractor on the loam, constant pulls 2-9 kN: drawbar pull against rear slip, 2WD and MFWD",
     "strict, at 5 pulls", &tractor_drawbar_pull},
};

}  // namespace

std::string_view section_title(ClaimSection section) {
  switch (section) {
    case ClaimSection::tyre_closed_forms: return "Tyre models against closed forms";
    case ClaimSection::tyre_trends: return "Tyre models against the seed's trends";
    case ClaimSection::hard_ground: return "The spoke tyre on hard ground against its own data";
    case ClaimSection::vehicle: return "The tractor";
  }
  return "";
}

const std::vector<Claim>& validation_claims() { return kClaims; }

ClaimOutcome run_claim(const Claim& claim) {
  try {
    return claim.run();
  } catch (const std::exception& e) {
    return {std::string("error: ") + e.what(), "", false, {}};
  }
}

}  // namespace offroad::scenarios
