// The description of a single-axle trailer on a drawbar: plain data, SI units; a trailer file's
// keys, defaults and rules are those of vehicle/trailer_spec_fields.h. The defaults are the shipped
// scenarios/trailers/farm-trailer-5t.yaml (a test checks that the two agree); every figure is an
// estimate for a small single-axle tipping farm trailer (no published data sheet was used).
//
// Trailer frame: origin on the ground under the middle of the axle, x forward (towards the hitch
// eye), y left, z up.
#pragma once

#include <string>

#include <Eigen/Dense>

#include "vehicle/ballast.h"

#include "vehicle/tractor_spec.h"

namespace offroad::vehicle {

struct TrailerSpec {
  std::string name = "farm-trailer-5t";

  // The empty trailer: frame, body, drawbar, axle and wheels (estimates).
  double empty_mass_kg = 2000.0;           // > 0
  double empty_cg_ahead_of_axle_m = 0.5;   // its centre of mass ahead of the axle
  double empty_cg_height_m = 0.8;          // > 0
  // Inertias of the empty trailer about its own centre of mass (estimates: radii of gyration about
  // 0.8 m in roll, 1.5 m in pitch and 1.6 m in yaw for a 4.5 m long, 2 m wide frame and body).
  double empty_roll_inertia_kg_m2 = 1300.0;   // > 0
  double empty_pitch_inertia_kg_m2 = 4500.0;  // > 0
  double empty_yaw_inertia_kg_m2 = 5000.0;    // > 0

  // The payload: a uniform box of the given size, its centre at the given place (a size of 0 in
  // every direction makes it a point mass). 0 kg: the trailer runs empty.
  double payload_mass_kg = 3000.0;          // >= 0
  double payload_cg_ahead_of_axle_m = 0.4;
  double payload_cg_height_m = 1.4;         // > 0
  double payload_length_m = 3.6;            // along x; >= 0
  double payload_width_m = 1.9;             // along y; >= 0
  double payload_height_m = 0.6;            // along z; >= 0

  double drawbar_length_m = 4.0;  // hitch eye ahead of the axle, horizontal; > 0
  double hitch_eye_height_m = 0.45;  // above the ground, trailer level; >= 0

  // The axle: tyre, model, map, track, wheel spin inertia, vertical damping (as a tractor axle's).
  AxleSpec axle{"13.6-38-estimate", nullptr, TyreMapMode::automatic, 1.80, 25.0, 0.15};
  double brake_torque_max_Nm = 8000.0;  // each wheel, full brake input; >= 0
  double brake_lock_speed_radps = 1e-5;  // a held wheel creeps at most this fast; in [1e-9, 1]
};

// The loaded trailer as one rigid body: mass, centre of mass (trailer frame) and inertia about it
// (trailer axes): the empty trailer and the payload box joined with the parallel-axis theorem.
MassProperties loaded_mass(const TrailerSpec& spec);

// The loaded trailer's moment balance at rest on level ground under gravity g: the hitch eye carries
// m g c / l (c the centre of mass ahead of the axle, l the drawbar length), the axle the rest. The
// tractor's static start takes the first (vehicle::Equipment::hitch_static_load_N), the trailer's
// the second.
double static_hitch_load_N(const TrailerSpec& spec, double g);

}  // namespace offroad::vehicle
