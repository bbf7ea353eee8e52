// The multi-spoke tyre on deformable soil, seed chapter 5 (eq. 5.1-5.39): a plane of radial spokes
// 1 deg apart, each with radial (eq. 5.2), circumferential (5.9) and lateral (5.10) tip stiffness,
// pressed into Bekker soil (5.3) and sheared by Janosi-Hanamoto stress (5.7). Each spoke in the
// deformable front region balances spoke and soil forces (5.4, 5.11, 5.12) with the geometry of
// 5.15; behind the point of greatest sinkage the soil is compacted and does not spring back
// (5.16-5.23). The entry angle theta1 is found so that the vertical sum (5.25) equals the load.
// On a hard surface (soil.is_hard) the Sharp and El-Nashar model of spoke_hard.h is used instead.
// docs/models.md (section 10) gives the equations in full and every interpretation of the seed.
#pragma once

#include <string_view>
#include <vector>

#include "tyre/soil.h"
#include "tyre/spoke_profile.h"
#include "tyre/tyre_model.h"
#include "tyre/tyre_spec.h"

namespace offroad::tyre {

struct SpokeParams {
  double radius_m = 0.42;         // R, unloaded spoke length; > 0
  double contact_width_m = 0.204;  // b, Table 4.1 (eq. 5.3, CAH = b R dtheta cos theta); > 0
  SpokeStiffness stiffness;        // K1, K2, K4, K5, K6, K7 and the spacing dtheta (section 5.3)
};
// For a caller that evaluates the model every step, tyre/tyre_map.h tabulates it (the vehicle does).

// Soft-soil spoke engine shared with SimpleModel (chapter 3 is the planar, linear-spring case).
namespace detail {
TyreForces soft_soil_spoke_forces(const SpokeTyre& tyre, const Soil& soil, const OperatingPoint& op, bool is_static,
                                  WarmStart* warm, std::vector<SpokeSample>* profile);
}  // namespace detail

class SpokeModel final : public TyreModel {
 public:
  using Params = SpokeParams;

  static Params params_from(const TyreSpec& spec, const Soil& soil);
  // Throws std::invalid_argument naming the field when a parameter is out of its range.
  SpokeModel(Params params, Soil soil);

  std::string_view name() const override { return "spoke"; }
  TyreForces evaluate(const OperatingPoint& op, WarmStart* warm = nullptr) const override;

  // The direct model whatever the mode, with one SpokeSample per spoke in contact (front to rear).
  TyreForces evaluate_profile(const OperatingPoint& op, std::vector<SpokeSample>& out) const;
  // The tyre lowered vertically onto the soil, not rolling (Fig. 7.1): forces and profile.
  TyreForces evaluate_static_profile(double load_N, std::vector<SpokeSample>& out) const;

  const Params& params() const { return params_; }
  const SpokeTyre& tyre() const { return tyre_; }

 private:

  Params params_;
  Soil soil_;
  SpokeTyre tyre_;
};

}  // namespace offroad::tyre
