#include "tyre/soil.h"

#include <cassert>
#include <cmath>

namespace offroad::tyre {

double bekker_pressure(const Soil& soil, double width_m, double sinkage_m) {
  assert(width_m > 0.0);
  if (sinkage_m <= 0.0) return 0.0;
  const double modulus = soil.cohesive_modulus / width_m + soil.frictional_modulus;  // eq. 3.2
  return modulus * std::pow(sinkage_m, soil.sinkage_exponent);                        // eq. 3.2
}

double bekker_sinkage(const Soil& soil, double width_m, double pressure_Pa) {
  assert(width_m > 0.0);
  if (soil.is_hard || pressure_Pa <= 0.0) return 0.0;
  const double modulus = soil.cohesive_modulus / width_m + soil.frictional_modulus;
  return std::pow(pressure_Pa / modulus, 1.0 / soil.sinkage_exponent);  // eq. 3.2 inverted
}

double shear_strength(const Soil& soil, double normal_pressure_Pa) {
  const double sigma = std::max(normal_pressure_Pa, 0.0);
  if (soil.is_hard) return soil.friction_coefficient * sigma;     // eq. 2.47
  return soil.cohesion_Pa + sigma * std::tan(soil.friction_angle_rad);  // eq. 2.16
}

double shear_mobilisation(const Soil& soil, double shear_displacement_m) {
  // -expm1 keeps full precision for j << K, where 1 - exp(-j/K) would cancel.
  return -std::expm1(-std::max(shear_displacement_m, 0.0) / soil.shear_deformation_modulus_m);  // eq. 2.15
}

double janosi_shear_stress(const Soil& soil, double normal_pressure_Pa, double shear_displacement_m) {
  return shear_strength(soil, normal_pressure_Pa) * shear_mobilisation(soil, shear_displacement_m);  // eq. 3.1
}

double rubber_friction_stress(const Soil& soil, double normal_pressure_Pa) {
  const double sigma = std::max(normal_pressure_Pa, 0.0);
  if (soil.is_hard) return soil.friction_coefficient * sigma;                  // eq. 2.47
  return soil.adhesion_Pa + sigma * std::tan(soil.rubber_friction_angle_rad);  // eq. 2.17
}

PassiveCoefficients rankine_passive_coefficients(double friction_angle_rad) {
  const double t = std::tan(M_PI / 4.0 + friction_angle_rad / 2.0);
  const double kp = t * t;
  return {kp / 2.0, 2.0 * std::sqrt(kp), kp};
}

double passive_resistance_per_length(const Soil& soil, double depth_m) {
  if (soil.is_hard || depth_m <= 0.0) return 0.0;
  const PassiveCoefficients n = rankine_passive_coefficients(soil.friction_angle_rad);
  const double z = depth_m;
  return (soil.unit_weight_N_per_m3 * z * z * n.n_gamma + soil.cohesion_Pa * z * n.n_c +
          soil.surcharge_Pa * z * n.n_q) *
         std::cos(soil.rubber_friction_angle_rad);  // eq. 2.54
}

}  // namespace offroad::tyre
