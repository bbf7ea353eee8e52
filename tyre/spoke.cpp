#include "tyre/spoke.h"

#include <array>
#include <cassert>
#include <limits>
#include <stdexcept>
#include <string>

#include "tyre/slip_kinematics.h"
#include "tyre/spoke_hard.h"

namespace offroad::tyre {

namespace detail {

namespace {

struct Sums {
  double fx = 0.0, fy = 0.0, fz = 0.0, mz = 0.0, rr = 0.0, z_max = 0.0;
  double x_front = -1e300, x_rear = 1e300;
  bool ok = true;
  int spokes = 0;
};

struct SpokeState {
  bool contact = false;
  bool ok = true;
  double z = 0.0, dr = 0.0, eta_x = 0.0, eta_y = 0.0, fr = 0.0, p = 0.0, normal = 0.0;
  double sin_tip = 0.0, cos_tip = 1.0;  // of the spoke angle theta
  ShearSplit shear;
};

// One spoke at angle theta in the patch entered at theta1. The circumferential deflection eta_x
// shears the tip along the ground surface: it moves the tip horizontally by eta_x cos(theta)
// (eq. 3.19) but not vertically, so the eta_x sin(theta) terms of eq. 5.15 / 5.23 are left out of
// the tip height (see the docs: with them, tips at the rear press themselves into the ground as
// they stick, and the load-driven solve has no continuous solution on stiff ground).
struct SoftSpoke {
  const SpokeTyre& t;
  const Soil& soil;
  const KinematicGradient& g;
  double cos1 = 1.0, theta = 0.0, x_touch = 0.0, dy = 0.0;
  bool compacted = false;
  double z_compacted = 0.0;
  double z_guess = 0.0, lambda_guess = 0.0;

  void tip_angle(SpokeState& st, double eta) const {
    st.eta_x = eta;
    st.sin_tip = std::sin(theta);
    st.cos_tip = std::cos(theta);
  }
  double cah(const SpokeState& st) const {
    return t.width_m * t.radius_m * t.spacing_rad * st.cos_tip;  // CAH, the arc's horizontal projection
  }

  // Shear split and the new eta_x (eq. 5.5-5.14, 5.39) once DR and the normal pressure are known.
  void shear(SpokeState& st) const {
    const double R = t.radius_m, k4 = t.circumferential_N_per_m;
    const double s = st.sin_tip, c = st.cos_tip, eta_in = st.eta_x;
    const double ky = t.lateral_stiffness(st.dr);
    const double strength = shear_strength(soil, st.p) * cah(st);  // tau_max CAH of eq. 5.7 / 5.17
    const double eta_balance = st.fr * s / (k4 * c);  // eta_x at which K4 eta_x cos = f_r sin
    // Horizontal tip position (eq. 3.19) and its rate with eta_x; the spoke's horizontal force per
    // metre of horizontal tip movement is then K4.
    const double x_tip = (R - st.dr) * s + eta_in * c;
    const double rate = c;
    const double kx = k4;
    if (g.locked) {  // no rolling: every tip slides along (-1, tan alpha) at full soil strength
      const double n = std::hypot(g.gx, t.lateral ? g.gy : 0.0);
      st.shear.fx = strength * g.gx / n;
      st.shear.fy = t.lateral ? strength * g.gy / n : 0.0;
      st.shear.jx = -std::numeric_limits<double>::infinity();
      st.shear.jy = (t.lateral && g.gy != 0.0) ? std::copysign(std::numeric_limits<double>::infinity(), g.gy) : 0.0;
    } else {
      // Soil shear displacement j_x = (where the tip touched the soil) - (where it is now), eq. 5.13
      // and 5.35-5.38 with the geometry of eq. 3.19, written as dx - (spoke's share).
      const double dx = x_touch - x_tip + rate * (eta_in - eta_balance);
      st.shear = split_janosi(strength, soil.shear_deformation_modulus_m, kx, ky, dx, t.lateral ? dy : 0.0,
                              lambda_guess);
      st.ok = st.ok && st.shear.converged;
    }
    st.eta_y = (ky > 0.0) ? st.shear.fy / ky : 0.0;  // eq. 5.12 / 5.19
    st.eta_x = st.shear.fx / (k4 * c) + eta_balance;  // eq. 5.11 / 5.18: K4 eta_x cos - f_r sin = f_sx
  }

  SpokeState deformable(double eta) const {
    SpokeState st;
    tip_angle(st, eta);
    const double R = t.radius_m, k4 = t.circumferential_N_per_m;
    const double s = st.sin_tip, c = st.cos_tip, area = cah(st);
    // Sinkage with the spoke undeflected radially; eq. 5.15 gives DR = (zg - Z) / cos(theta).
    const double zg = R * c - R * cos1;
    // Out of contact the spoke is unloaded and springs back: eta_x = 0.
    st.eta_x = 0.0;
    if (zg <= 0.0) return st;
    const double carried_by_bending = k4 * eta * s;  // the eta_x K4 sin part of eq. 5.25
    if (-t.radial_force(zg / c) * c - carried_by_bending >= 0.0) return st;  // tip not pressing
    st.eta_x = eta;
    const double n = soil.sinkage_exponent;
    auto vertical = [&](double z) -> std::pair<double, double> {
      const double dr = (zg - z) / c;
      const double p = bekker_pressure(soil, t.width_m, z);  // eq. 5.3
      const double fr = t.radial_force(dr);                  // eq. 5.2
      const double value = p * area - fr * c - carried_by_bending;  // eq. 5.4 as a vertical balance
      if (std::abs(value) <= 1e-11 * (p * area + fr * c) + 1e-12) return {0.0, 1.0};
      const double dp = (z > 0.0) ? n * p / z : 1e300;
      return {value, dp * area + t.radial_slope(dr)};
    };
    if (vertical(zg).first <= 0.0) {
      st.z = zg;  // the soil carries less than the bending term even at DR = 0
    } else {
      const RootResult r = newton_bracketed(vertical, 0.0, zg, std::clamp(z_guess, 0.0, zg), 1e-15 * zg, 200);
      st.z = r.x;
      st.ok = r.converged;
    }
    st.dr = (zg - st.z) / c;
    st.fr = t.radial_force(st.dr);
    st.p = bekker_pressure(soil, t.width_m, st.z);
    st.normal = st.p * area;
    st.contact = true;
    shear(st);
    return st;
  }

  SpokeState compacted_region(double eta) const {
    SpokeState st;
    tip_angle(st, eta);
    const double R = t.radius_m, k4 = t.circumferential_N_per_m;
    const double s = st.sin_tip, c = st.cos_tip;
    st.z = z_compacted;
    st.dr = R - (R * cos1 + z_compacted) / c;  // eq. 5.23: the tip on the compacted surface
    st.fr = t.radial_force(st.dr);
    st.normal = st.fr * c + k4 * eta * s;  // eq. 5.16: P_g A_c
    if (st.dr <= 0.0 || st.normal <= 0.0) {
      st.eta_x = 0.0;  // out of contact the spoke is unloaded and springs back
      st.normal = 0.0;
      return st;
    }
    st.p = st.normal / cah(st);
    st.contact = true;
    shear(st);
    return st;
  }

  SpokeState solve(double eta_guess, bool& converged) const {
    SpokeState st;
    auto h = [&](double eta) {
      st = compacted ? compacted_region(eta) : deformable(eta);
      const double r = eta - st.eta_x;
      return (std::abs(r) <= 1e-13 + 1e-10 * std::abs(eta)) ? 0.0 : r;
    };
    const double R = t.radius_m;
    const RootResult r = solve_bracketed_secant(h, eta_guess, [](double x0, double f0) { return x0 - f0; },
                                                -0.5 * R, 0.5 * R, 1e-14, 100);
    converged = r.converged && st.ok;
    return st;
  }
};

Sums march(const SpokeTyre& t, const Soil& soil, double theta1, const KinematicGradient& g, bool is_static,
           std::vector<SpokeSample>* profile) {
  Sums sums;
  const double R = t.radius_m, dth = t.spacing_rad, cos1 = std::cos(theta1), sin1 = std::sin(theta1);
  const double k4 = t.circumferential_N_per_m;
  const double first = is_static ? (std::floor(theta1 / dth - 0.5) + 0.5) * dth : theta1 - 0.5 * dth;
  SoftSpoke sp{t, soil, g};
  sp.cos1 = cos1;
  double eta_guess = 0.0;
  for (int i = 0; i < kMaxSpokesInContact; ++i) {
    const double th = first - i * dth;
    if (th <= -M_PI / 2.0) break;
    sp.theta = th;
    const double arc = R * (theta1 - th);  // tread travelled since entry, x of eq. 5.35-5.38
    sp.x_touch = is_static ? R * std::sin(th) : R * sin1 - arc * (1.0 - g.gx);
    sp.dy = is_static ? 0.0 : g.gy * arc;  // eq. 5.36 / 5.38
    bool converged = true;
    SpokeState st = sp.solve(eta_guess, converged);
    if (!sp.compacted && !is_static && st.contact && st.z < sums.z_max) {
      // Past the deepest point the soil is unloaded and, with no elastic recovery, stays at Z_max
      // (section 3.3): the compacted region of eq. 5.16-5.23 begins at this spoke. Its rear end is
      // where the tip leaves that surface, theta2 of eq. 3.22 for an undeflected spoke.
      sp.compacted = true;
      sp.z_compacted = sums.z_max;
      st = sp.solve(eta_guess, converged);
    }
    if (!converged) sums.ok = false;
    if (!st.contact) {
      if (th < 0.0) break;  // behind the bottom: the tip has left the ground
      continue;
    }
    sums.z_max = std::max(sums.z_max, st.z);
    eta_guess = st.eta_x;
    sp.z_guess = st.z;
    sp.lambda_guess = st.shear.lambda;
    const double s = st.sin_tip, c = st.cos_tip;
    const double fx = -st.fr * s + k4 * st.eta_x * c;  // ground force on the tyre, X (eq. 3.21 / 5.11)
    const double fz = st.fr * c + k4 * st.eta_x * s;   // eq. 5.25 per spoke
    const double fy = st.shear.fy;
    const double x = (R - st.dr) * s + st.eta_x * c;   // tip position forward of the wheel centre
    sums.fx += fx;
    sums.fy += fy;
    sums.fz += fz;
    sums.mz += x * fy - st.eta_y * fx;  // about the wheel centre's vertical, shifted below
    sums.rr += st.fr * s;
    sums.x_front = std::max(sums.x_front, x);
    sums.x_rear = std::min(sums.x_rear, x);
    ++sums.spokes;
    if (profile) {
      SpokeSample p;
      p.x_m = x;
      p.theta_rad = th;
      p.fx_N = fx;
      p.fy_N = fy;
      p.fz_N = fz;
      p.fg_N = st.normal;
      p.fs_N = std::hypot(st.shear.fx, st.shear.fy);
      p.eta_x_m = st.eta_x;
      p.eta_y_m = st.eta_y;
      p.radial_deflection_m = st.dr;
      p.jx_m = st.shear.jx;
      p.jy_m = st.shear.jy;
      p.j_m = std::hypot(st.shear.jx, st.shear.jy);
      p.sinkage_m = st.z;
      profile->push_back(p);
    }
  }
  return sums;
}

}  // namespace

TyreForces soft_soil_spoke_forces(const SpokeTyre& t, const Soil& soil, const OperatingPoint& op, bool is_static,
                                  WarmStart* warm, std::vector<SpokeSample>* profile) {
  assert(op.load_N > 0.0);
  const double load = op.load_N;
  const KinematicGradient g = is_static ? KinematicGradient{} : kinematic_gradient(op.slip, op.slip_angle_rad);
  Sums sums;
  auto h = [&](double theta1) {
    sums = march(t, soil, theta1, g, is_static, nullptr);
    const double r = sums.fz - load;
    return (std::abs(r) <= kLoadTolerance * load) ? 0.0 : r;
  };
  // Fz grows about as theta1^(2n+1) for a rigid wheel in Bekker soil: the second guess.
  const double exponent = 1.0 / (2.0 * soil.sinkage_exponent + 1.0);
  auto next = [&](double x0, double f0) {
    const double fz = f0 + load;
    return fz > 0.0 ? x0 * std::pow(load / fz, exponent) : 2.0 * x0;
  };
  double guess;
  if (warm && warm->valid && warm->entry_angle_rad > 0.0) {
    guess = warm->entry_angle_rad;
  } else {
    // Rigid-wheel sinkage (Bekker): z0 = [3W / ((3 - n)(k_c + b k_phi) sqrt(D))]^(2/(2n+1)),
    // plus the spoke deflection on a rigid plane.
    const double n = soil.sinkage_exponent;
    const double k = soil.cohesive_modulus + t.width_m * soil.frictional_modulus;
    const double z0 = std::pow(3.0 * load / ((3.0 - n) * k * std::sqrt(2.0 * t.radius_m)), 2.0 / (2.0 * n + 1.0));
    guess = entry_angle_guess(t.radius_m, z0 + rigid_plane_deflection_guess(t, load));
  }
  const RootResult r = solve_bracketed_secant(h, guess, next, 1e-6, kMaxEntryAngle, 1e-13, 80);
  if (profile) {
    profile->clear();
    sums = march(t, soil, r.x, g, is_static, profile);
  }
  TyreForces out;
  // The search stops on the load tolerance (1e-5); a result within 1e-3 of the load is accepted.
  const bool load_met = std::abs(sums.fz - load) <= 1e-3 * load;
  if (!load_met) {
    out.status = r.converged ? SolveStatus::not_converged : SolveStatus::no_bracket;
  } else {
    out.status = sums.ok ? SolveStatus::ok : SolveStatus::not_converged;
  }
  // The contact centre is the middle of the contact line (the origin of Fig. 3.3); x_m and Mz refer
  // to it. The march measured x from below the wheel centre.
  const double x_centre = sums.spokes > 0 ? 0.5 * (sums.x_front + sums.x_rear) : 0.0;
  sums.mz -= x_centre * sums.fy;
  if (profile)
    for (SpokeSample& p : *profile) p.x_m -= x_centre;
  out.fx_N = sums.fx;
  if (t.lateral) {
    out.fy_N = sums.fy;
    out.mz_Nm = sums.mz;
  }
  out.fz_N = sums.fz;
  out.rolling_resistance_N = sums.rr;
  out.sinkage_m = sums.z_max;
  out.contact_length_m = sums.spokes > 0 ? sums.x_front - sums.x_rear + t.radius_m * t.spacing_rad : 0.0;
  if (warm) {
    warm->valid = true;
    warm->entry_angle_rad = r.x;
    warm->sinkage_m = sums.z_max;
  }
  return out;
}

}  // namespace detail

namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (!ok)
    throw std::invalid_argument(std::string("spoke model: ") + field + " = " + std::to_string(value) + ": must be " +
                                rule);
}

constexpr int kQuantities = 7;  // Fx, Fy, Mz, rolling resistance, sinkage, contact length, status

// Weights of the four nodes around x for a cubic Hermite interpolant whose node slopes are the
// three-point (non-uniform) finite differences; one-sided at the ends. idx receives node indices.
void cubic_weights(const std::vector<double>& nodes, double x, std::array<int, 4>& idx, std::array<double, 4>& w) {
  const int n = static_cast<int>(nodes.size());
  int i = static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), x) - nodes.begin()) - 1;
  i = std::clamp(i, 0, n - 2);
  const double x0 = nodes[i], x1 = nodes[i + 1], h = x1 - x0;
  const double u = std::clamp((x - x0) / h, 0.0, 1.0);
  const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
  const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
  for (int k = 0; k < 4; ++k) {
    idx[k] = std::clamp(i - 1 + k, 0, n - 1);
    w[k] = 0.0;
  }
  // Slope at node j as weights on f[j-1], f[j], f[j+1] (the weights go to slots jm, j0, jp).
  auto add_slope = [&](int j, double scale, int slot_m, int slot_0, int slot_p) {
    if (j == 0) {
      const double d = nodes[1] - nodes[0];
      w[slot_0] -= scale / d;
      w[slot_p] += scale / d;
    } else if (j == n - 1) {
      const double d = nodes[n - 1] - nodes[n - 2];
      w[slot_m] -= scale / d;
      w[slot_0] += scale / d;
    } else {
      const double a = nodes[j] - nodes[j - 1], b = nodes[j + 1] - nodes[j];
      w[slot_m] += scale * (-b / (a * (a + b)));
      w[slot_0] += scale * ((b - a) / (a * b));
      w[slot_p] += scale * (a / (b * (a + b)));
    }
  };
  w[1] += h00;
  w[2] += h01;
  add_slope(i, h10 * h, 0, 1, 2);
  add_slope(i + 1, h11 * h, 1, 2, 3);
}

}  // namespace

SpokeParams SpokeModel::params_from(const TyreSpec& spec, const Soil&) {
  SpokeParams p;
  p.radius_m = spec.unloaded_radius_m;
  p.contact_width_m = spec.contact_width_m;
  p.stiffness = spec.spoke;
  return p;
}

SpokeModel::SpokeModel(Params params, Soil soil) : params_(params), soil_(std::move(soil)) {
  const SpokeStiffness& k = params_.stiffness;
  require(params_.radius_m > 0.0, "radius_m", params_.radius_m, "> 0");
  require(params_.contact_width_m > 0.0, "contact_width_m", params_.contact_width_m, "> 0");
  require(k.radial_force_max_N > 0.0, "K1 radial_force_max_N", k.radial_force_max_N, "> 0");
  require(k.radial_shape_per_m > 0.0, "K2 radial_shape_per_m", k.radial_shape_per_m, "> 0");
  require(k.circumferential_N_per_m > 0.0, "K4 circumferential_N_per_m", k.circumferential_N_per_m, "> 0");
  require(k.lateral_N_per_m > 0.0, "K5 lateral_N_per_m", k.lateral_N_per_m, "> 0");
  require(k.lateral_softening >= 0.0, "K6 lateral_softening", k.lateral_softening, ">= 0");
  require(k.lateral_softening_exponent > 0.0, "K7 lateral_softening_exponent", k.lateral_softening_exponent, "> 0");
  require(k.spacing_rad >= M_PI / 1000.0 && k.spacing_rad <= 10.0 * M_PI / 180.0, "spacing_rad", k.spacing_rad,
          "in [0.18 deg, 10 deg]");
  if (soil_.is_hard)
    require(soil_.friction_coefficient > 0.0, "soil friction_coefficient", soil_.friction_coefficient, "> 0 (hard)");
  tyre_.radius_m = params_.radius_m;
  tyre_.width_m = params_.contact_width_m;
  tyre_.spacing_rad = k.spacing_rad;
  tyre_.linear_radial = false;
  tyre_.radial_force_max_N = k.radial_force_max_N;
  tyre_.radial_shape_per_m = k.radial_shape_per_m;
  tyre_.circumferential_N_per_m = k.circumferential_N_per_m;
  tyre_.lateral = true;
  tyre_.lateral_N_per_m = k.lateral_N_per_m;
  tyre_.lateral_softening = k.lateral_softening;
  tyre_.lateral_softening_exponent = k.lateral_softening_exponent;
  if (params_.tabulated) {
    require(params_.table_slips >= 8, "table_slips", params_.table_slips, ">= 8");
    require(params_.table_slip_angles >= 4, "table_slip_angles", params_.table_slip_angles, ">= 4");
    require(params_.table_loads >= 4, "table_loads", params_.table_loads, ">= 4");
    require(params_.table_slip_angle_max_rad > 0.0 && params_.table_slip_angle_max_rad < M_PI / 2.0,
            "table_slip_angle_max_rad", params_.table_slip_angle_max_rad, "in (0, pi/2)");
    require(params_.table_load_min_N > 0.0, "table_load_min_N", params_.table_load_min_N, "> 0");
    require(params_.table_load_max_N > params_.table_load_min_N, "table_load_max_N", params_.table_load_max_N,
            "> table_load_min_N");
    build_table();
  }
}

TyreForces SpokeModel::evaluate_direct(const OperatingPoint& op, WarmStart* warm) const {
  if (soil_.is_hard) return hard_surface_spoke_forces(tyre_, soil_.friction_coefficient, op, warm, nullptr);
  return detail::soft_soil_spoke_forces(tyre_, soil_, op, false, warm, nullptr);
}

TyreForces SpokeModel::evaluate(const OperatingPoint& op, WarmStart* warm) const {
  if (params_.tabulated && !table_.empty() && op.load_N >= load_nodes_.front() && op.load_N <= load_nodes_.back() &&
      std::abs(op.slip_angle_rad) <= angle_nodes_.back())
    return evaluate_table(op);
  return evaluate_direct(op, warm);
}

TyreForces SpokeModel::evaluate_profile(const OperatingPoint& op, std::vector<SpokeSample>& out) const {
  if (soil_.is_hard) return hard_surface_spoke_forces(tyre_, soil_.friction_coefficient, op, nullptr, &out);
  return detail::soft_soil_spoke_forces(tyre_, soil_, op, false, nullptr, &out);
}

TyreForces SpokeModel::evaluate_static_profile(double load_N, std::vector<SpokeSample>& out) const {
  if (soil_.is_hard) return hard_surface_spoke_static(tyre_, soil_.friction_coefficient, load_N, &out);
  OperatingPoint op;
  op.load_N = load_N;
  return detail::soft_soil_spoke_forces(tyre_, soil_, op, true, nullptr, &out);
}

void SpokeModel::build_table() {
  const int ns = params_.table_slips, na = params_.table_slip_angles, nw = params_.table_loads;
  slip_nodes_.resize(ns);
  angle_nodes_.resize(na);
  load_nodes_.resize(nw);
  // Slip nodes s = sign(u) |u|^1.5 for u uniform in [-1, 1]: the force rises fastest near s = 0.
  for (int i = 0; i < ns; ++i) {
    const double u = -1.0 + 2.0 * i / (ns - 1);
    slip_nodes_[i] = std::copysign(std::pow(std::abs(u), 1.5), u);
  }
  for (int i = 0; i < na; ++i) angle_nodes_[i] = params_.table_slip_angle_max_rad * i / (na - 1);
  // Load nodes in geometric progression: the forces bend most with load at light loads.
  for (int i = 0; i < nw; ++i)
    load_nodes_[i] =
        params_.table_load_min_N * std::pow(params_.table_load_max_N / params_.table_load_min_N, double(i) / (nw - 1));
  load_nodes_.back() = params_.table_load_max_N;
  table_.assign(static_cast<size_t>(ns) * na * nw * kQuantities, 0.0);
  for (int iw = 0; iw < nw; ++iw) {
    for (int ia = 0; ia < na; ++ia) {
      WarmStart warm;
      for (int is = 0; is < ns; ++is) {
        OperatingPoint op;
        op.slip = slip_nodes_[is];
        op.slip_angle_rad = angle_nodes_[ia];
        op.load_N = load_nodes_[iw];
        const TyreForces f = evaluate_direct(op, &warm);
        double* q = &table_[((static_cast<size_t>(iw) * na + ia) * ns + is) * kQuantities];
        q[0] = f.fx_N.value_or(0.0);
        q[1] = f.fy_N.value_or(0.0);
        q[2] = f.mz_Nm.value_or(0.0);
        q[3] = f.rolling_resistance_N.value_or(0.0);
        q[4] = f.sinkage_m.value_or(0.0);
        q[5] = f.contact_length_m.value_or(0.0);
        q[6] = static_cast<double>(static_cast<int>(f.status));
      }
    }
  }
}

TyreForces SpokeModel::evaluate_table(const OperatingPoint& op) const {
  const int ns = params_.table_slips, na = params_.table_slip_angles;
  const double alpha = std::abs(op.slip_angle_rad);
  const double sign = op.slip_angle_rad < 0.0 ? -1.0 : 1.0;  // Fy and Mz are odd in alpha
  std::array<int, 4> is, ia;
  std::array<double, 4> ws, wa;
  cubic_weights(slip_nodes_, std::clamp(op.slip, -1.0, 1.0), is, ws);
  cubic_weights(angle_nodes_, alpha, ia, wa);
  std::array<int, 4> iw;
  std::array<double, 4> ww;
  cubic_weights(load_nodes_, op.load_N, iw, ww);
  std::array<double, kQuantities> acc{};
  double worst = 0.0;
  for (int l = 0; l < 4; ++l) {
    for (int a = 0; a < 4; ++a) {
      for (int s = 0; s < 4; ++s) {
        const double w = ww[l] * wa[a] * ws[s];
        const double* q = &table_[((static_cast<size_t>(iw[l]) * na + ia[a]) * ns + is[s]) * kQuantities];
        for (int k = 0; k < kQuantities - 1; ++k) acc[k] += w * q[k];
        if (w != 0.0) worst = std::max(worst, q[kQuantities - 1]);
      }
    }
  }
  TyreForces out;
  out.fx_N = acc[0];
  out.fy_N = sign * acc[1];
  out.mz_Nm = sign * acc[2];
  out.fz_N = op.load_N;
  out.rolling_resistance_N = acc[3];
  out.sinkage_m = acc[4];
  out.contact_length_m = acc[5];
  out.status = static_cast<SolveStatus>(static_cast<int>(worst));
  return out;
}

}  // namespace offroad::tyre
