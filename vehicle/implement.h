// A mounted implement (docs/models.md section 13.1): a rigid body carried by one of the tractor's
// linkages (the rear three-point hitch or the front linkage), at the lift height the hydraulics
// hold, with a draft acting at its centre of resistance. The implement's weight and its draft reach
// the chassis through the linkage, so the rear axle takes the weight transfer a real tractor shows.
//
// The linkage is held rigid in the body's pitch: an ODE slider along the chassis's z with both stops
// at the lift height. A real three-point hitch is a four-bar linkage whose implement pitches about a
// virtual hitch point; that freedom is not modelled, so the draft's whole moment reaches the tractor
// (the moment balance of the tests).
//
// Implement frame: x along the tractor's forward axis, z up; positions are measured from the
// linkage's lower-link points, away from the tractor (behind a rear linkage, ahead of a front one).
#pragma once

#include <ode/ode.h>

#include <string>

#include <Eigen/Dense>

#include "vehicle/drawbar.h"
#include "vehicle/tractor_spec.h"

namespace offroad::vehicle {

enum class Mount { rear, front };

struct ImplementSpec {
  std::string name;
  double mass_kg = 600.0;               // > 0
  double cg_distance_m = 1.0;           // centre of mass from the lower-link points, away from the tractor; >= 0
  double cg_height_m = 0.65;            // above the ground in the working position (lift 0)
  double roll_inertia_kg_m2 = 250.0;    // about its centre of mass; > 0
  double pitch_inertia_kg_m2 = 200.0;   // > 0
  double yaw_inertia_kg_m2 = 350.0;     // > 0
  // The soil's (or crop's) resistance: the drawbar's laws. draft.depth is the working depth T at
  // lift 0: lifting the implement by h works it at T - h, and every law scales with that depth
  // (D497's draft is linear in T); out of the soil (h >= T) it has no draft. With depth 0 the tool
  // does not work the soil (a mower): its draft does not depend on the lift.
  DrawbarSpec draft;
  double resistance_distance_m = 1.0;   // centre of resistance from the lower-link points, away from the tractor; >= 0
  double resistance_height_m = 0.0;     // above the ground at lift 0 (< 0: in the soil)
  double vertical_draft_ratio = 0.0;    // downward soil force on the tool per unit of draft (suction); in [-1, 1]
};

// The sides (x, y, z) of the box of uniform density with the implement's mass and inertias, as
// the video draws it; an inertia set no box has (one inertia above the sum of the other two) gives
// its thin side 5 cm.
Eigen::Vector3d implement_box_size(const ImplementSpec& spec);

// The draft of `spec` worked `lift_m` above its working position at forward speed v (>= 0), N.
double implement_draft_N(const ImplementSpec& spec, double lift_m, double speed_mps);

// Draft control (docs/models.md 13.1): the hydraulics lift the implement while its draft is above
// the set value and lower it while below, at lift_rate * (draft - set) / band at most, so that the
// draft settles near the set value.
struct DraftControl {
  bool enabled = false;
  double set_draft_N = 0.0;   // > 0
  double band_N = 2000.0;     // the draft error that moves the lift at the full lift rate; > 0
};

// Where an implement sits on its tractor: in the vehicle frame, at a lift height.
struct ImplementPlacement {
  Eigen::Vector3d cg_vehicle;           // its centre of mass at lift 0
  Eigen::Vector3d resistance_vehicle;   // its centre of resistance at lift 0
};
ImplementPlacement implement_placement(const ImplementSpec& spec, const LinkageSpec& linkage, Mount mount);

// The implement in ODE. Made by the Tractor once its chassis stands in its static pose.
class MountedImplement {
 public:
  // `chassis_cg_vehicle`: where the chassis body's centre of mass (its ODE origin) lies in the
  // vehicle frame, so that the implement is placed on the chassis's present pose and velocity.
  MountedImplement(dWorldID world, dBodyID chassis, const Eigen::Vector3d& chassis_cg_vehicle, const ImplementSpec& spec,
                   const LinkageSpec& linkage, Mount mount, double initial_lift_m);
  ~MountedImplement();
  MountedImplement(const MountedImplement&) = delete;
  MountedImplement& operator=(const MountedImplement&) = delete;

  // One step's forces: the lift moved towards `lift_command_m` (or by draft control) at the lift
  // rate, the stops set there, and the draft applied at the centre of resistance.
  void apply(double lift_command_m, const DraftControl& control, double dt);

  const ImplementSpec& spec() const { return spec_; }
  Mount mount() const { return mount_; }
  double lift_m() const { return lift_; }
  double draft_N() const { return draft_; }              // the magnitude acting now (>= 0)
  double vertical_force_N() const { return vertical_; }  // its downward component now
  Eigen::Vector3d position() const;                      // centre of mass, world
  Eigen::Matrix3d rotation() const;
  Eigen::Vector3d velocity() const;
  dBodyID body() const { return body_; }

 private:
  ImplementSpec spec_;
  LinkageSpec linkage_;
  Mount mount_;
  dBodyID chassis_;
  dBodyID body_ = nullptr;
  dJointID slider_ = nullptr;
  Eigen::Vector3d resistance_local_;  // centre of resistance in the body's frame
  double initial_lift_ = 0.0;         // the slider's zero
  double lift_ = 0.0;
  double draft_ = 0.0, vertical_ = 0.0;
};

}  // namespace offroad::vehicle
