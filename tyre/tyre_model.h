// The one interface of every tyre model: an operating point in, forces out.
//
// Tyre axis system. The seed's Fig. 3.3 puts the origin at the contact centre, X forward along the
// wheel plane, Y in the ground plane and Z normal to the ground, pointing down. We turn that frame
// half a turn about X, so that Z points up (out of the ground) and Y to the left, the convention of
// the vehicle and world (ISO 8855). The conversion to the world frame is written once, in
// sim/contact_frame.h. In this frame, with forces acting on the tyre from the ground:
//   Fx > 0  tractive force (forward);  Fx < 0 braking force;
//   Fy > 0  for slip angle alpha > 0, where alpha > 0 means the contact point moves to the right
//           of the wheel plane (the wheel points left of its path, as in a left turn);
//   Fz > 0  the vertical load carried (the seed's W);
//   Mz      moment about +Z at the contact centre; an aligning moment is negative for alpha > 0.
// Fx is the net force: the shear (thrust or braking) force less the compaction (rolling)
// resistance, which every model also reports alone as rolling_resistance_N, for information; the
// vehicle applies Fx as it is and never adds a second rolling resistance. axle_torque_Nm is the
// moment of the ground forces about the wheel axis, with its sign turned so that it is the torque
// the axle must supply to keep the wheel spinning steadily: positive when driving. Strip models
// put their shear force at the unloaded radius R and give the compaction resistance no moment;
// the spoke models sum r x f over the spoke tips, where the radial spoke forces pass through the
// hub and only the tangential K4 eta_x has a moment (docs/models.md, "Force convention").
// The contact centre is the origin of the seed's Fig. 3.3, the middle of the line of contact. Models
// with a rigid rectangular patch put it below the wheel centre; the spoke models find it ahead of
// that point on soft soil and say where (contact_offset_m), so that the vehicle applies the forces
// and Mz at the point they belong to.
// Slip, eq. 4.8 / 4.9: s = 1 - U/(omega R) in [0, 1] when driving, s = (omega R - U)/U in [-1, 0]
// when braking; s = -1 is a locked wheel, s = 1 a wheel spinning on the spot.
#pragma once

#include <numbers>
#include <optional>
#include <span>
#include <string_view>

#include "tyre/field.h"

namespace offroad::tyre {

struct SoilProfile;  // tyre/repetitive_loading.h

struct OperatingPoint {
  double slip = 0.0;            // s, eq. 4.8 / 4.9; in [-1, 1]
  double slip_angle_rad = 0.0;  // alpha; in (-pi/2, pi/2)
  double load_N = 5.2e3;        // W (Table 4.1); > 0
  double speed_mps = 1.0;       // U, forward speed of the wheel centre; >= 0 (used by spoke models)
  // The soil's history along the track under the contact (a terrain with memory); nullptr or a
  // virgin profile: fresh soil everywhere. Models that compute sinkage read it: the spoke models
  // per spoke tip, the strip models at the contact centre. Sinkage stays measured from the
  // original surface.
  const SoilProfile* history = nullptr;
};

// The ranges of OperatingPoint's members, stated once: every input of operating points (`offroad
// tyre`, the C interface, Python) checks against these.
struct OperatingPointRanges {
  static constexpr Range slip = Range::between(-1.0, 1.0);
  static constexpr Range slip_angle_rad = Range::between(-std::numbers::pi / 2, std::numbers::pi / 2, false, false);
  static constexpr Range load_N = Range::positive();
  static constexpr Range speed_mps = Range::non_negative();
};

enum class SolveStatus {
  ok,
  not_converged,   // an iteration hit its limit; values are the last iterate
  no_bracket,      // a root was not bracketed where it had to be; values are a fallback
};

std::string_view to_string(SolveStatus status);

// A quantity a model does not define is empty, not zero.
struct TyreForces {
  std::optional<double> fx_N;
  std::optional<double> fy_N;
  std::optional<double> fz_N;
  std::optional<double> mz_Nm;
  std::optional<double> rolling_resistance_N;  // compaction resistance, already part of fx_N (> 0 opposes rolling)
  std::optional<double> axle_torque_Nm;        // torque the axle must supply at steady state (> 0 driving)
  std::optional<double> sinkage_m;
  std::optional<double> tyre_deflection_m;    // the carcass's own radial deflection (spoke models: the largest DR)
  std::optional<double> contact_length_m;
  // Distance of the contact centre ahead of the point below the wheel centre, along x; empty means 0.
  std::optional<double> contact_offset_m;
  SolveStatus status = SolveStatus::ok;
};

// State a model may keep between calls for one wheel (a warm start). Models that need none
// ignore it. Plain data, so a wheel owns one without heap allocation.
struct WarmStart {
  bool valid = false;
  double entry_angle_rad = 0.0;
  double sinkage_m = 0.0;
  // Spoke models: the point solved and the entry angle's sensitivities, for the next first guess.
  double load_N = 0.0;                      // vertical load of that solution
  double load_slope = 0.0;                  // d ln(Fz) / d ln(entry angle) there; 0 = unknown
  double slip = 0.0;                        // s of that solution
  double slip_angle_rad = 0.0;              // alpha of that solution
  double entry_angle_per_slip = 0.0;        // d ln(entry angle) / ds, learnt from previous steps
  double entry_angle_per_slip_angle = 0.0;  // d ln(entry angle) / d alpha, 1/rad, likewise
};

class TyreModel {
 public:
  virtual ~TyreModel() = default;

  // Registered name, e.g. "extended".
  virtual std::string_view name() const = 0;

  // Steady-state forces at an operating point. The point must satisfy the ranges of
  // OperatingPoint (the loaders check user input; here only debug asserts).
  virtual TyreForces evaluate(const OperatingPoint& op, WarmStart* warm = nullptr) const = 0;
};

// Evaluates points in order into out (out.size() == points.size()), as `offroad tyre` tabulates
// them: a run of consecutive points with the same load, slip and speed is a line, evaluated with
// one warm start carried from each point to the next; each line starts cold. The warm start only
// speeds a solver up, but a solver stops within its tolerance of the root, so the last digits
// depend on where it started: `offroad tyre`, the C interface's tables and Python's
// offroad.tyre all go through here, and agree to the last digit.
void evaluate_lines(const TyreModel& model, std::span<const OperatingPoint> points, std::span<TyreForces> out);

}  // namespace offroad::tyre
