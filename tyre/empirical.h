// The empirical model of section 2.1.2: exponential lateral force and traction coefficients,
// combined through the friction ellipse (eq. 2.11) or Krick's linear law (eq. 2.10); a locked
// wheel gives the resultant of eq. 2.12 opposite the sliding velocity. LFC'max and B may come from
// the mobility-number fits of Gee-Clough (eq. 2.5/2.6) or McAllister (eq. 2.7-2.9).
#pragma once

#include "tyre/model_options.h"
#include "tyre/soil.h"
#include "tyre/tyre_model.h"
#include "tyre/tyre_spec.h"

namespace offroad::tyre {

struct EmpiricalParams {
  EmpiricalConstants constants;
  EllipseCombination combination = EllipseCombination::friction_ellipse;
  MobilityFit mobility_fit = MobilityFit::none;
  // Inputs of the mobility number (eq. 2.3), used only with a mobility fit.
  double cone_index_Pa = 0.0;      // C, of the soil; > 0 with a fit
  double section_width_m = 0.19;   // b
  double diameter_m = 0.84;        // d
  double deflection_m = 0.04;      // delta
  double section_height_m = 0.19;  // h
  // The patch for the compaction resistance and the shear force's lever arm (tyre/compaction.h):
  // the empirical fits give the shear (gross) forces, which are zero at zero slip.
  double contact_width_m = 0.204;  // b; > 0
  double contact_length_m = 0.36;  // l; > 0
  double radius_m = 0.42;          // R, unloaded radius; > 0
};

// Mobility number EMOB of eq. 2.3: (C b d / W) sqrt(delta/h) / (1 + b/(2d)).
double mobility_number(double cone_index_Pa, double section_width_m, double diameter_m, double load_N,
                       double deflection_m, double section_height_m);

// LFC'max and B for a mobility number, by the chosen fit; `given` supplies what a fit leaves open.
EmpiricalConstants apply_mobility_fit(MobilityFit fit, double emob, const EmpiricalConstants& given);

class EmpiricalModel final : public TyreModel {
 public:
  using Params = EmpiricalParams;

  static Params params_from(const TyreSpec& spec, const Soil& soil);
  EmpiricalModel(Params params, const Soil& soil);

  std::string_view name() const override { return "empirical"; }
  TyreForces evaluate(const OperatingPoint& op, WarmStart* warm = nullptr) const override;

  // The constants in force at a load (the mobility fits depend on it).
  EmpiricalConstants constants_at(double load_N) const;

 private:
  Params params_;
  Soil soil_;
};

}  // namespace offroad::tyre
