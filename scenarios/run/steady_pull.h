// A straight pull at a constant drawbar force on flat ground, run until it settles and averaged:
// the one set-up of the drawbar-pull, front-drive and power-balance tests (tests/vehicle) and of
// the tractor claims of `offroad validate` (scenarios/validation.cpp), so that the tests and the
// report measure the same run. It only drives and records the tractor; what a measurement should
// be is for each caller to work out (the tyre models alone, a balance of forces or of power).
#pragma once

#include "tyre/soil.h"
#include "tyre/tyre_spec.h"
#include "vehicle/tractor.h"
#include "vehicle/tractor_spec.h"
#include "vehicle/wheel.h"

namespace offroad::scenarios {

// Sets the tractor's drawbar to a constant pull and returns the controls a straight pull drives
// with: 3rd gear (about 4 km/h at rated engine speed, a field working speed), full throttle, the
// front drive as asked (it engages only with front_drive_available).
vehicle::TractorControls constant_pull(vehicle::Tractor& tractor, double pull_N, bool front_drive = false);

struct SteadyPullCase {
  double pull_N = 6.0e3;
  bool front_drive = false;
  // From 1 m/s with free-rolling wheels: after 15 s the four net Fx carry the pull within 0.5 %
  // (what the drawbar-pull test allows for the transients left), and the last 2 s are averaged.
  double start_speed_mps = 1.0;
  double run_s = 15.0;
  double average_s = 2.0;
};

// Means over the averaging window, per wheel.
struct SteadyWheel {
  double slip = 0.0;                  // s the wheel gave its model (forward convention, eq. 4.8 at the unloaded R)
  double fx_N = 0.0;                  // net Fx, tyre frame
  double fz_N = 0.0;                  // vertical load
  double rolling_resistance_N = 0.0;  // the model's compaction resistance (inside Fx)
  double tyre_torque_Nm = 0.0;        // moment of the ground forces about the axle (-axle torque)
  double drive_torque_Nm = 0.0;       // what the transmission gave the wheel (driveline state)
  double omega_radps = 0.0;           // wheel spin
  double rim_speed_mps = 0.0;         // omega times the unloaded radius (the radius slip is measured with)
  double contact_speed_mps = 0.0;     // U, forward speed of the contact point
};

struct SteadyPull {
  double speed_mps = 0.0;  // chassis forward speed
  double pull_N = 0.0;     // drawbar pull (> 0 resisting)
  vehicle::PerWheel<SteadyWheel> wheel{};
  bool completed = false;  // ran the whole time without stopping and without numerical trouble
  // Sums and means of an axle's two wheels, left first.
  double axle_fx(vehicle::Axle a) const { return wheel[left_wheel(a)].fx_N + wheel[right_wheel(a)].fx_N; }
  double axle_slip(vehicle::Axle a) const { return 0.5 * (wheel[left_wheel(a)].slip + wheel[right_wheel(a)].slip); }
  double front_fx() const { return axle_fx(vehicle::Axle::front); }
  double rear_fx() const { return axle_fx(vehicle::Axle::rear); }
  double front_slip() const { return axle_slip(vehicle::Axle::front); }
  double rear_slip() const { return axle_slip(vehicle::Axle::rear); }
};

// Runs the tractor (its own world, flat ground of `soil`) through the case.
SteadyPull run_steady_pull(const vehicle::TractorSpec& spec, const tyre::TyreSpec& front_tyre,
                           const tyre::TyreSpec& rear_tyre, const tyre::Soil& soil, const SteadyPullCase& c);

}  // namespace offroad::scenarios
