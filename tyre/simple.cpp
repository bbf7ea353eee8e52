#include "tyre/simple.h"

#include <stdexcept>
#include <string>

#include "tyre/spoke.h"
#include "tyre/soil_fields.h"
#include "tyre/spoke_hard.h"
#include "tyre/tyre_spec_fields.h"

namespace offroad::tyre {

namespace {
constexpr double kOneDegree = M_PI / 180.0;
}  // namespace

SimpleParams SimpleModel::params_from(const TyreSpec& spec, const Soil&) {
  SimpleParams p;
  p.radius_m = spec.unloaded_radius_m;
  p.contact_width_m = spec.contact_width_m;
  p.spacing_rad = spec.spoke.spacing_rad;
  // Per-spoke stiffnesses scale with the arc a spoke stands for.
  p.radial_stiffness_N_per_m = 4.15e3 * (p.spacing_rad / kOneDegree);
  p.circumferential_stiffness_N_per_m =
      spec.longitudinal_stiffness_N_per_m3 * spec.contact_width_m * spec.unloaded_radius_m * p.spacing_rad;
  return p;
}

SimpleModel::SimpleModel(Params params, Soil soil) : params_(params), soil_(std::move(soil)) {
  // The tyre and soil files' rules (tyre/tyre_spec_fields.h, tyre/soil_fields.h), one copy.
  constexpr std::string_view who = "simple model";
  require(tyre_spec_field("unloaded_radius"), params_.radius_m, who);
  require(tyre_spec_field("contact_width"), params_.contact_width_m, who);
  require(tyre_spec_field("spoke.spacing"), params_.spacing_rad, who);
  if (soil_.is_hard) require(soil_field("friction_coefficient"), soil_.friction_coefficient, who);
  // The two spring rates are derived in params_from, not read from a file: their rule is here.
  if (!(params_.radial_stiffness_N_per_m > 0.0))
    throw_invalid(who, "radial_stiffness_N_per_m", params_.radial_stiffness_N_per_m, range_text_si(Range::positive()));
  if (!(params_.circumferential_stiffness_N_per_m > 0.0))
    throw_invalid(who, "circumferential_stiffness_N_per_m", params_.circumferential_stiffness_N_per_m,
                  range_text_si(Range::positive()));
  tyre_.radius_m = params_.radius_m;
  tyre_.width_m = params_.contact_width_m;
  tyre_.spacing_rad = params_.spacing_rad;
  tyre_.linear_radial = true;
  tyre_.radial_linear_N_per_m = params_.radial_stiffness_N_per_m;
  tyre_.circumferential_N_per_m = params_.circumferential_stiffness_N_per_m;
  tyre_.lateral = false;
}

TyreForces SimpleModel::evaluate(const OperatingPoint& op, WarmStart* warm) const {
  OperatingPoint planar = op;
  planar.slip_angle_rad = 0.0;
  if (soil_.is_hard) return hard_surface_spoke_forces(tyre_, soil_.friction_coefficient, planar, warm, nullptr);
  return detail::soft_soil_spoke_forces(tyre_, soil_, planar, false, warm, nullptr);
}

TyreForces SimpleModel::evaluate_profile(const OperatingPoint& op, std::vector<SpokeSample>& out) const {
  OperatingPoint planar = op;
  planar.slip_angle_rad = 0.0;
  if (soil_.is_hard) return hard_surface_spoke_forces(tyre_, soil_.friction_coefficient, planar, nullptr, &out);
  return detail::soft_soil_spoke_forces(tyre_, soil_, planar, false, nullptr, &out);
}

TyreForces SimpleModel::evaluate_static_profile(double load_N, std::vector<SpokeSample>& out) const {
  if (soil_.is_hard) return hard_surface_spoke_static(tyre_, soil_.friction_coefficient, load_N, &out);
  OperatingPoint op;
  op.load_N = load_N;
  return detail::soft_soil_spoke_forces(tyre_, soil_, op, true, nullptr, &out);
}

}  // namespace offroad::tyre
