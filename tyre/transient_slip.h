// Transient slip: the seed's relaxation-length lag (eq. 2.13 / 2.14) applied to the tread
// deflection, written in distance so that it stays defined at zero speed.
//
// Two deflection states per wheel, u (longitudinal) and v (lateral), in metres:
//   du/dt = V_sx - (V_r / sigma_x) u,   V_sx = omega R - U,   V_r = max(|omega R|, |U|)
//   dv/dt = V_sy - (|U| / sigma_y) v,   V_sy = -V_y
// with U, V_y the contact point's velocity along the tyre's x and y (tyre_model.h) and omega R
// the tread speed. Written per distance rolled, dx = V_r dt, the longitudinal equation is
// du/dx = V_sx/V_r - u/sigma_x: eq. 2.13 with the force replaced by the deflection that makes it.
// The transient slip s' = u / sigma_x and slip angle alpha' = atan(v / sigma_y) are what the tyre
// model is called with. In steady state they are exactly the seed's definitions:
//   driving  (omega R > U >= 0): s' = (omega R - U) / (omega R)      eq. 4.8
//   braking  (U > omega R >= 0): s' = (omega R - U) / U              eq. 4.9
//   locked   (omega = 0, U > 0): s' = -1;  spinning on the spot (U = 0): s' = 1
//   tan alpha' = -V_y / |U|                                          (slip angle, sim/contact_frame.h)
// At standstill (V_r = U = 0) nothing relaxes: u and v hold and the tyre acts as a spring of
// stiffness C_s / sigma_x (C_alpha / sigma_y), a bristle that lets a braked tractor stand on a
// slope. When the tread and the ground move in opposite directions |s'| could pass 1; it is
// clamped there, as is alpha' at slip_angle_max_rad (a tyre sliding sideways on the spot).
// The deflections are signed in the world sense (u > 0 pushes the vehicle forward); reversing is
// handled by direction(): the tyre models are written for forward motion.
#pragma once

namespace offroad::tyre {

struct TransientSlipParams {
  double longitudinal_relaxation_length_m = 0.21;  // sigma_x, eq. 2.13 for Fx; > 0
  double lateral_relaxation_length_m = 0.42;       // sigma_y = l_r, eq. 2.13: about the rolling radius; > 0
  double slip_angle_max_rad = 1.5533430342749532;  // cap on |alpha'| (89 deg); in (0, pi/2)
};

// The contact's motion over one step, in the tyre frame.
struct ContactMotion {
  double forward_speed_mps = 0.0;  // U, signed (< 0 reversing)
  double lateral_speed_mps = 0.0;  // V_y, signed (> 0 to the left)
  double tread_speed_mps = 0.0;    // omega R, signed
};

struct DeflectionRates {
  double du_dt_mps = 0.0;
  double dv_dt_mps = 0.0;
};

class TransientSlip {
 public:
  explicit TransientSlip(const TransientSlipParams& params = {});

  // Exact update over dt with the motion held (the linear ODEs solved in closed form).
  void advance(const ContactMotion& m, double dt_s);
  // The state rates at motion m (zero where a clamp holds the state).
  DeflectionRates rates(const ContactMotion& m) const;

  // Signed transient slip u / sigma_x in [-1, 1] (world sense: > 0 drives forward).
  double slip() const { return u_ / p_.longitudinal_relaxation_length_m; }
  // Transient slip angle atan(v / sigma_y), > 0 when the contact moves right of the wheel plane.
  double slip_angle_rad() const;
  double deflection_x_m() const { return u_; }
  double deflection_y_m() const { return v_; }

  // +1 when the wheel runs forward, -1 when it runs backward: the sign of U + omega R (the mean of
  // ground and tread speeds), +1 at a tie.
  static double direction(const ContactMotion& m) {
    return m.forward_speed_mps + m.tread_speed_mps < 0.0 ? -1.0 : 1.0;
  }
  // The slip in the models' forward convention (eq. 4.8 / 4.9): direction() * slip().
  double model_slip(const ContactMotion& m) const { return direction(m) * slip(); }

  // The steady-state slip and slip angle of a motion (for tests and initialisation).
  static double steady_slip(const ContactMotion& m);
  static double steady_slip_angle_rad(const ContactMotion& m);

  void reset(double slip, double slip_angle_rad);
  const TransientSlipParams& params() const { return p_; }

 private:
  TransientSlipParams p_;
  double u_ = 0.0, v_ = 0.0;
  double v_max_ = 0.0;  // sigma_y tan(slip_angle_max)
};

}  // namespace offroad::tyre
