// What the spoke models (chapter 3 "simple", chapter 5 "spoke", and the Sharp and El-Nashar hard
// surface model of section 2.1.4) share: the description of a spoked tyre and the per-spoke record
// of a contact-patch profile. See docs/models.md (section 10) for the equations and interpretations.
#pragma once

#include <cmath>

namespace offroad::tyre {

// One spoke's state at its position in the contact patch, in the tyre frame of tyre_model.h
// (X forward, Y left, Z up; forces act on the tyre from the ground).
struct SpokeSample {
  double x_m = 0.0;                  // tip position along the patch, forward of the contact centre
  double theta_rad = 0.0;            // spoke angle from the downward vertical, forward positive
  double fx_N = 0.0;                 // ground force on the tyre through this spoke, X
  double fy_N = 0.0;                 // ... Y
  double fz_N = 0.0;                 // ... Z (vertical), eq. 5.25 per spoke
  double fg_N = 0.0;                 // ground normal force p * CAH, eq. 5.3 / 5.16
  double fs_N = 0.0;                 // soil shear force magnitude, eq. 5.7 / 5.17
  double eta_x_m = 0.0;              // circumferential tip deflection, eq. 5.9
  double eta_y_m = 0.0;              // lateral tip deflection, eq. 5.10
  double radial_deflection_m = 0.0;  // DR, eq. 5.2
  double jx_m = 0.0;                 // soil shear displacement, X (infinite for a locked wheel)
  double jy_m = 0.0;                 // ... Y
  double j_m = 0.0;                  // resultant, eq. 5.8
  double sinkage_m = 0.0;            // Z below the undisturbed surface, eq. 5.15 / 5.23
};

// The laws of one spoke and the wheel they make. Per-spoke stiffnesses belong to the given spacing.
struct SpokeTyre {
  double radius_m = 0.42;        // R, unloaded radius
  double width_m = 0.204;        // b, contact width (eq. 3.2 / 5.3)
  double spacing_rad = 0.017453292519943295;  // d theta between spokes

  // Radial law: linear f_r = K_r DR (eq. 3.6) or saturating f_r = K1 (1 - e^(-K2 DR)) (eq. 5.2).
  bool linear_radial = false;
  double radial_linear_N_per_m = 4.15e3;  // K_r, eq. 3.6
  double radial_force_max_N = 4.8e3;      // K1, eq. 5.2
  double radial_shape_per_m = 64.0;       // K2, eq. 5.2
  double circumferential_N_per_m = 14.0e3;  // K4 (eq. 5.9) or K_x (eq. 3.5)
  // Lateral law, eq. 5.10: K5 (1 - K6 DR^K7). `lateral` false: a planar model (chapter 3).
  bool lateral = true;
  double lateral_N_per_m = 15.4e3;        // K5
  double lateral_softening = 100.0;       // K6
  double lateral_softening_exponent = 1.95;  // K7

  double radial_force(double dr) const {
    if (dr <= 0.0) return 0.0;
    if (linear_radial) return radial_linear_N_per_m * dr;                  // eq. 3.6
    return -radial_force_max_N * std::expm1(-radial_shape_per_m * dr);     // eq. 5.2
  }
  double radial_slope(double dr) const {
    if (linear_radial) return radial_linear_N_per_m;
    return radial_force_max_N * radial_shape_per_m * std::exp(-radial_shape_per_m * std::max(dr, 0.0));
  }
  // Lateral tip stiffness of eq. 5.10. The bracket 1 - K6 DR^K7 would turn negative (a spoke that
  // pushes the tip further out) beyond DR = K6^(-1/K7), 94 mm for the seed's values; it is clamped
  // at zero there, so a spoke never has negative lateral stiffness.
  double lateral_stiffness(double dr) const {
    if (!lateral) return 0.0;
    const double bracket = 1.0 - lateral_softening * std::pow(std::max(dr, 0.0), lateral_softening_exponent);
    return lateral_N_per_m * std::max(bracket, 0.0);  // eq. 5.10, clamped
  }
};

}  // namespace offroad::tyre
