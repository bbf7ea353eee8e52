// Jurkat and Brady's model (section 2.1.3.3): Dugoff's road tyre (eq. 2.38-2.46, 2.50-2.53) whose
// elastic tread stress is limited by the smaller of rubber friction (eq. 2.47) and soil shear
// (eq. 2.48), eq. 2.49. On a hard surface only friction limits it and the model is Dugoff's.
#pragma once

#include "tyre/soil.h"
#include "tyre/tyre_model.h"
#include "tyre/tyre_spec.h"

namespace offroad::tyre {

struct JurkatBradyParams {
  double contact_width_m = 0.204;                     // b; > 0
  double contact_length_m = 0.36;                     // l; > 0
  double radius_m = 0.42;                            // R, unloaded radius: the shear force's lever arm (axle torque); > 0
  double longitudinal_stiffness_N_per_m3 = 2950.0e3;  // k_xn, eq. 2.40 / 2.42 (= C'x); > 0
  double lateral_stiffness_N_per_m3 = 1115.0e3;       // k_yn, eq. 2.41 / 2.43 (= C'y); > 0
};

class JurkatBradyModel final : public TyreModel {
 public:
  using Params = JurkatBradyParams;
  static Params params_from(const TyreSpec& spec, const Soil& soil);
  JurkatBradyModel(Params params, const Soil& soil);

  std::string_view name() const override { return "jurkat-brady"; }
  TyreForces evaluate(const OperatingPoint& op, WarmStart* warm = nullptr) const override;

 private:
  Params params_;
  Soil soil_;
};

}  // namespace offroad::tyre
