// Kinematics of a tread point crossing the contact patch, shared by every strip and spoke model.
#pragma once

namespace offroad::tyre {

// Displacement of a tread point relative to the ground per metre of travel through the patch
// (measured along the patch in tyre coordinates, from the front edge). The kinematic displacement
// at distance x from the front is (x * gx, x * gy); it is what tyre deflection and soil shear
// share between them (eq. 4.4-4.7, 5.35-5.38).
//   traction, s in [0, 1]:  gx = s,           gy = (1 - s) tan(alpha)      eq. 4.6 / 4.7, 5.35 / 5.36
//   braking,  s in (-1, 0]: gx = s/(1 + s),   gy = tan(alpha)/(1 + s)      eq. 4.4 / 4.5, 5.37 / 5.38
// In braking the seed writes s/(1 - s) with the skid s as a magnitude; with s signed that is
// s/(1 + s) (docs/models.md, "Slip kinematics").
// At s = -1 (locked) the displacement is unbounded; locked() is then true and (gx, gy) hold the
// sliding direction (-1, tan alpha), not a gradient.
struct KinematicGradient {
  double gx = 0.0;
  double gy = 0.0;
  bool locked = false;
};

KinematicGradient kinematic_gradient(double slip, double slip_angle_rad);

// The same wheel motion's slip (eq. 4.8 / 4.9) measured against another radius: `slip` is taken
// with radius r_from, the result with r_to. Through the speed ratio q = omega r / U of each
// (driving: s = 1 - 1/q, q >= 1; braking: s = q - 1), with q_to = q_from r_to / r_from; locked
// (-1) and spinning on the spot (1) stay where they are. Slip in [-1, 1], radii > 0.
double slip_at_radius(double slip, double r_from, double r_to);

}  // namespace offroad::tyre
