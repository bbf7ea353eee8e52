// The simple tyre force model of seed chapter 3 (eq. 3.1-3.28): the tyre as a plane of spokes with
// linear radial (eq. 3.6) and circumferential (eq. 3.5) stiffness, pressed into Bekker soil (3.2)
// and sheared by Janosi-Hanamoto stress (3.1). Static tyre (3.2, eq. 3.7-3.15) and steady rolling
// (3.3: deformable region 3.16-3.21, compacted region 3.22-3.28, no elastic recovery of the soil).
// Planar: it gives the vertical and longitudinal forces only, so Fy and Mz are left empty.
// It is the planar, linear-spring case of the chapter 5 engine (tyre/spoke.h); on a hard surface it
// uses the Sharp and El-Nashar spoke model (tyre/spoke_hard.h). See docs/models.md (section 10).
#pragma once

#include <string_view>
#include <vector>

#include "tyre/soil.h"
#include "tyre/spoke_profile.h"
#include "tyre/tyre_model.h"
#include "tyre/tyre_spec.h"

namespace offroad::tyre {

struct SimpleParams {
  double radius_m = 0.42;          // R, undeformed tyre radius (eq. 3.11); > 0
  double contact_width_m = 0.204;  // b, Table 4.1 (eq. 3.2); > 0
  double spacing_rad = 0.017453292519943295;  // d theta, 1 deg (eq. 3.19); the tyre file's spoke.spacing rule
  // K_r, eq. 3.6, per spoke at this spacing. 4.15 kN/m is the value at which the seed's predicted
  // hard-surface load-deflection curve met Plackett's data (3.4 remark 4); read per 1 deg spoke it
  // gives 38 mm deflection and a 0.35 m contact at 5.2 kN on hard ground, close to Table 4.1's
  // l = 0.36 m. > 0.
  double radial_stiffness_N_per_m = 4.15e3;
  // K_x, eq. 3.5, per spoke: C'_x b R d theta from Table 4.1 (2950 kN/m^3 x 0.204 m x 0.42 m x
  // 1 deg = 4.41 kN/m), the tread stiffness of chapter 4 spread over one spoke's strip. > 0.
  double circumferential_stiffness_N_per_m = 4.41e3;
};

class SimpleModel final : public TyreModel {
 public:
  using Params = SimpleParams;

  static Params params_from(const TyreSpec& spec, const Soil& soil);
  // Throws std::invalid_argument naming the field when a parameter is out of its range.
  SimpleModel(Params params, Soil soil);

  std::string_view name() const override { return "simple"; }
  // Steady rolling at op.slip (the slip angle is ignored: the model is planar).
  TyreForces evaluate(const OperatingPoint& op, WarmStart* warm = nullptr) const override;
  TyreForces evaluate_profile(const OperatingPoint& op, std::vector<SpokeSample>& out) const;
  // The static tyre of section 3.2 (eq. 3.7-3.15): lowered vertically, not rolling.
  TyreForces evaluate_static_profile(double load_N, std::vector<SpokeSample>& out) const;

  const Params& params() const { return params_; }

 private:
  Params params_;
  Soil soil_;
  SpokeTyre tyre_;
};

}  // namespace offroad::tyre
