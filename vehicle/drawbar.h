// Drawbar load at the hitch point: constant, speed-dependent (F0 + F1 v + F2 v^2) or the ASABE
// D497 draft of a tillage tool, draft = F_i [A + B S + C S^2] W T. The draft resists motion: it
// acts backwards along the tractor's heading (horizontal) against the hitch's forward speed, and
// at standstill it is friction, holding up to the draft (regularised below hold_speed_mps so that
// a stalled tractor stays put rather than being dragged back).
#pragma once

namespace offroad::vehicle {

enum class DrawbarKind { none, constant, speed_dependent, asabe_d497 };

struct DrawbarSpec {
  DrawbarKind kind = DrawbarKind::none;
  double pull_N = 0.0;                 // constant: F; >= 0
  // speed-dependent: F0 + F1 v + F2 v^2, v the hitch's forward speed in m/s.
  double f0_N = 0.0;                   // >= 0
  double f1_N_s_per_m = 0.0;           // >= 0
  double f2_N_s2_per_m2 = 0.0;         // >= 0
  // ASABE D497, converted to SI at loading: the standard's tables give A in N/(m cm) (per metre of
  // width and centimetre of depth), B in N/(m cm km/h), C in N/(m cm (km/h)^2); in SI, per metre of
  // depth and with S in m/s: A_si = 100 A, B_si = 360 B, C_si = 1296 C.
  double texture_factor = 1.0;         // F_i (fine 1, medium, coarse soils per the tables); > 0
  double a_N_per_m2 = 0.0;             // A; >= 0
  double b_N_s_per_m3 = 0.0;           // B; >= 0
  double c_N_s2_per_m4 = 0.0;          // C; >= 0
  double width_m = 0.0;                // W, implement width; >= 0
  double depth_m = 0.0;                // T, tillage depth; >= 0
  double hold_speed_mps = 0.02;        // below it the resistance is proportional to speed; > 0
};

// The draft magnitude at forward speed v >= 0.
double draft_N(const DrawbarSpec& spec, double speed_mps);

// The signed force along the tractor's forward direction at hitch forward speed v (< 0 when moving
// forward, > 0 when backing into the load): -draft(|v|) * clamp(v / hold_speed, -1, 1).
double drawbar_force_N(const DrawbarSpec& spec, double forward_speed_mps);

}  // namespace offroad::vehicle
