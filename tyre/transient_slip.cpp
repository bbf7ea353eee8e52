#include "tyre/transient_slip.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace offroad::tyre {

namespace {
// (1 - e^-a) / a, the weight of a held input over a step of a first-order lag; its series below
// 1e-8 (where expm1(-a)/a loses nothing either, but the division by a = 0 must be avoided).
double phi1(double a) { return a < 1e-8 ? 1.0 - 0.5 * a : -std::expm1(-a) / a; }

double rolling_speed(const ContactMotion& m) { return std::max(std::abs(m.tread_speed_mps), std::abs(m.forward_speed_mps)); }
}  // namespace

TransientSlip::TransientSlip(const TransientSlipParams& params) : p_(params) {
  assert(p_.longitudinal_relaxation_length_m > 0.0 && p_.lateral_relaxation_length_m > 0.0);
  assert(p_.slip_angle_max_rad > 0.0 && p_.slip_angle_max_rad < 1.5707963267948966);
  v_max_ = p_.lateral_relaxation_length_m * std::tan(p_.slip_angle_max_rad);
}

void TransientSlip::advance(const ContactMotion& m, double dt) {
  assert(dt >= 0.0);
  const double sx = p_.longitudinal_relaxation_length_m;
  const double sy = p_.lateral_relaxation_length_m;
  // Distance rolled over the step, in relaxation lengths (eq. 2.13: the lag runs in distance).
  const double ax = rolling_speed(m) * dt / sx;
  const double ay = std::abs(m.forward_speed_mps) * dt / sy;
  const double v_sx = m.tread_speed_mps - m.forward_speed_mps;
  const double v_sy = -m.lateral_speed_mps;
  u_ = u_ * std::exp(-ax) + v_sx * dt * phi1(ax);
  v_ = v_ * std::exp(-ay) + v_sy * dt * phi1(ay);
  u_ = std::clamp(u_, -sx, sx);
  v_ = std::clamp(v_, -v_max_, v_max_);
}

DeflectionRates TransientSlip::rates(const ContactMotion& m) const {
  const double sx = p_.longitudinal_relaxation_length_m;
  const double sy = p_.lateral_relaxation_length_m;
  DeflectionRates r;
  r.du_dt_mps = m.tread_speed_mps - m.forward_speed_mps - rolling_speed(m) / sx * u_;
  r.dv_dt_mps = -m.lateral_speed_mps - std::abs(m.forward_speed_mps) / sy * v_;
  if ((u_ >= sx && r.du_dt_mps > 0.0) || (u_ <= -sx && r.du_dt_mps < 0.0)) r.du_dt_mps = 0.0;
  if ((v_ >= v_max_ && r.dv_dt_mps > 0.0) || (v_ <= -v_max_ && r.dv_dt_mps < 0.0)) r.dv_dt_mps = 0.0;
  return r;
}

double TransientSlip::slip_angle_rad() const { return std::atan(v_ / p_.lateral_relaxation_length_m); }

double TransientSlip::steady_slip(const ContactMotion& m) {
  const double vr = rolling_speed(m);
  if (vr == 0.0) return 0.0;
  return std::clamp((m.tread_speed_mps - m.forward_speed_mps) / vr, -1.0, 1.0);
}

double TransientSlip::steady_slip_angle_rad(const ContactMotion& m) {
  return std::atan2(-m.lateral_speed_mps, std::abs(m.forward_speed_mps));
}

void TransientSlip::reset(double slip, double slip_angle_rad) {
  u_ = std::clamp(slip, -1.0, 1.0) * p_.longitudinal_relaxation_length_m;
  v_ = std::clamp(p_.lateral_relaxation_length_m * std::tan(slip_angle_rad), -v_max_, v_max_);
}

}  // namespace offroad::tyre
