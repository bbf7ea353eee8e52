// The description of a tractor: plain data, SI units; a tractor file's keys, defaults and rules are
// those of vehicle/tractor_spec_fields.h. Defaults are the project's default 2WD
// tractor of about 50 kW (facts.md section 5), the same values as the shipped
// scenarios/tractors/default-2wd.yaml (a test checks that the two agree). Where facts.md gives no
// published figure the value is an estimate, and says so.
//
// Vehicle frame: origin on the ground under the middle of the rear axle, x forward, y left, z up.
#pragma once

#include <string>

#include "vehicle/drawbar.h"
#include "vehicle/driveline.h"
#include "vehicle/steering.h"

namespace offroad::tyre {
struct ModelInfo;
}

namespace offroad::vehicle {

enum class TyreMapMode {
  automatic,  // tabulate the models too slow to call every step (extended, schwanghart, spoke, simple)
  on,         // always tabulate
  off,        // call the model every step
};

struct AxleSpec {
  std::string tyre;            // tyre file name (scenarios/tyres) or path
  // A model of tyre/model_registry.h, parsed from its name when the file is read; nullptr = the
  // default (tyre::default_model, the spoke model).
  const tyre::ModelInfo* tyre_model = nullptr;
  TyreMapMode tyre_map = TyreMapMode::automatic;
  double track_m = 1.5;        // wheel centre to wheel centre; > 0
  double wheel_inertia_kg_m2 = 3.0;  // spin inertia of one wheel and tyre; > 0
  // The tyre's vertical stiffness is not here: the spoke models give their own deflection, and
  // for the strip models it is the tyre file's rated_load / deflection (TyreSpec), one source.
  double tyre_vertical_damping_ratio = 0.15;  // of critical, for the static load on the wheel; in [0, 2]
};

struct FrontAxleSpec {
  double pivot_height_m = 0.60;     // h_p, oscillation pivot above the ground (estimate); in (0, cg height)
  double oscillation_stop_rad = 0.19198621771937624;  // 11 deg each way (estimate, typical 10-12 deg); in (0, 45 deg)
  double mass_kg = 250.0;           // beam, hubs, front wheels and tyres (estimate); in (0, tractor mass)
  double roll_inertia_kg_m2 = 80.0;   // about its own x through its centre of mass (estimate); > 0
  double pitch_inertia_kg_m2 = 15.0;  // (estimate); > 0
  double yaw_inertia_kg_m2 = 80.0;    // (estimate); > 0
};

struct LowSpeedSpec {
  // Damping of the tyre deflection states (the bristle damper of the standstill spring), as a
  // fraction of critical for the wheel's static load on the deflection spring C/sigma (estimate:
  // critical, so that a parked tractor settles in a few oscillations); >= 0.
  double deflection_damping_ratio = 1.0;
  // The damper fades as speed rises, V_f / (V_f + V_r): above a few V_f the relaxation lag of
  // eq. 2.13 alone shapes the transient (estimate); > 0.
  double deflection_damping_fade_speed_mps = 0.5;
  // Speed below which rolling resistance is scaled down linearly, so that it vanishes at rest
  // instead of switching sign with the slightest creep; > 0.
  double rolling_resistance_hold_speed_mps = 0.05;
};

// The hull: the points of the chassis and of the safety frame that meet the ground first when the
// tractor overturns (vehicle frame; each a left and right pair, symmetric about the centre line).
// The run stops at the first one's ground contact (Tractor::finish_step). Points, not shapes: a
// rollover study needs the instant and the part, not the crash. Estimates for a 50 kW 2WD tractor
// with 13.6-38 rear tyres (facts.md gives none): see the comments.
struct HullPoint {
  double x_m = 0.0;      // ahead of the rear axle
  double width_m = 0.0;  // left point to right point
  double height_m = 0.0; // above the ground in the design pose
};

struct HullSpec {
  // Bonnet front corners: 0.65 m ahead of the front axle (front weight bracket and grille), 0.8 m
  // apart, 1.35 m high (estimates, from side views of tractors of this class).
  HullPoint bonnet{2.95, 0.80, 1.35};
  // Rear mudguard tops: over the rear wheel centres (the rear track), 0.10 m above the 1.55 m
  // tyre diameter (estimates).
  HullPoint mudguards{0.0, 1.60, 1.65};
  // ROPS (a rear two-post safety frame) top corners: 0.30 m behind the rear axle, 1.0 m apart,
  // 2.45 m high. Estimates: tractors of 40-60 kW with a two-post frame stand 2.4-2.6 m high in
  // manufacturers' data, the frame's top above the clearance zone of ISO 5700 / OECD Code 4.
  HullPoint rops{-0.30, 1.00, 2.45};
};

// Ballast (docs/models.md section 13.1): it changes the tractor's mass, centre of mass and inertias
// and, cast on the rear wheels, their spin inertia; vehicle/ballast.h combines them.
enum class WheelBallastKind {
  cast,    // iron weights bolted to the wheel centre: a ring about the axle, spinning with the wheel
  liquid,  // water in the tyre, 75 % filled: it lies low in the tyre and does not spin with it
};

struct BallastSpec {
  double front_weights_kg = 0.0;          // on the weight carrier at the nose; >= 0
  double front_weights_x_m = 2.95;        // their centre ahead of the rear axle (estimate: 0.65 m ahead of the front axle)
  double front_weights_height_m = 0.75;   // their centre above the ground (estimate); >= 0
  double rear_wheel_kg = 0.0;             // on each rear wheel; >= 0
  WheelBallastKind rear_wheel_kind = WheelBallastKind::cast;
  double cast_radius_of_gyration_m = 0.35;  // of cast wheel weights about the axle (estimate: rim weights on a 38 in rim); > 0
};

// A linkage that carries a mounted implement (vehicle/implement.h): the three-point hitch at the
// rear, the front linkage. Its lower-link points are the implement's reference; the implement
// rides with them, rigidly, at the lift height the hydraulics hold (0: the working position).
struct LinkageSpec {
  double x_m = -1.05;          // the lower-link points ahead of the rear axle (negative: behind)
  double height_m = 0.25;      // above the ground in the working position; >= 0
  double lift_range_m = 0.75;  // lift above the working position at the top of the travel; > 0
  double lift_rate_mps = 0.25; // the hydraulics' lifting and lowering speed; > 0
};

struct TractorSpec {
  std::string name = "default-2wd";

  double mass_kg = 3000.0;       // operating mass, everything included (facts.md: 2600-3500 kg); > 0
  double wheelbase_m = 2.30;     // L (facts.md: 2.22-2.43 m); > 0
  // Centre of mass ahead of the rear axle, b: chosen so that each front tyre carries 5.2 kN
  // (Table 4.1), 35.3 % of the weight on the front axle (facts.md: about 30/70 to 35/65).
  double cg_ahead_of_rear_axle_m = 0.8128;  // in (0, L)
  double cg_height_m = 0.98;     // h: about 0.25 m above the rear axle (facts.md); > 0
  // Inertia of the whole tractor about its centre of mass (estimates: radii of gyration 0.71 m in
  // roll, 1.13 m in pitch, 1.08 m in yaw; not found published, facts.md).
  double roll_inertia_kg_m2 = 1500.0;   // > 0
  double pitch_inertia_kg_m2 = 3800.0;  // > 0
  double yaw_inertia_kg_m2 = 3500.0;    // > 0

  AxleSpec front{"7.50x18-table-4.1", nullptr, TyreMapMode::automatic, 1.50, 3.0, 0.15};
  AxleSpec rear{"13.6-38-estimate", nullptr, TyreMapMode::automatic, 1.60, 40.0, 0.15};
  FrontAxleSpec front_axle;

  DrivelineSpec driveline;
  SteeringSpec steering;
  // Hitch point in the vehicle frame (estimate: drawbar 0.45 m behind the rear axle, 0.45 m high,
  // within the 0.33-0.56 m drawbar heights of the tractor standards).
  double hitch_x_m = -0.45;
  double hitch_height_m = 0.45;
  // Estimates: category II lower links 1.05 m behind the rear axle, 0.25 m high when working; a
  // front linkage 0.55 m ahead of the front axle.
  LinkageSpec three_point;
  LinkageSpec front_linkage{2.85, 0.45, 0.55, 0.25};
  BallastSpec ballast;
  LowSpeedSpec low_speed;
  HullSpec hull;
};

}  // namespace offroad::vehicle
