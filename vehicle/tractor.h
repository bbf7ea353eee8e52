// The tractor in ODE: two rigid bodies and one joint.
//   chassis     everything but the front axle: frame, engine, cab, rear axle, rear wheels;
//   front axle  beam, hubs, front wheels; joined to the chassis by a hinge along the chassis x at
//               the pivot height, with stops at +-oscillation_stop (the oscillating front axle).
// The wheels are not bodies: their spin is a state integrated by the driveline together with the
// tyre forces (see driveline.h), the wheel masses ride in their carriers, and a wheel's forces
// reach its carrier at the contact point (tyre forces, Mz), at the wheel centre (rolling
// resistance) and as the reaction -I domega/dt of its spin. Wheel gyroscopics are neglected.
#pragma once

#include <ode/ode.h>

#include <array>
#include <memory>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "sim/events.h"
#include "sim/terrain.h"
#include "sim/world.h"
#include "tyre/tyre_model.h"
#include "tyre/tyre_spec.h"
#include "vehicle/ballast.h"
#include "vehicle/drawbar.h"
#include "vehicle/driveline.h"
#include "vehicle/implement.h"
#include "vehicle/steering.h"
#include "vehicle/tractor_spec.h"
#include "vehicle/wheel.h"
#include "vehicle/wheel_ground.h"

namespace offroad::vehicle {

struct Placement {
  double x_m = 0.0, y_m = 0.0;       // world position of the vehicle origin (ground under the rear axle centre)
  double heading_rad = 0.0;          // of the vehicle x axis, from world +x towards +y
  double forward_speed_mps = 0.0;    // initial speed, wheels rolling freely
};

struct TractorControls {
  double steer_rad = 0.0;            // mean steer command (> 0 left)
  DrivelineControls drive;
  double rear_lift_m = 0.0;          // three-point hitch: lift above the working position commanded
  double front_lift_m = 0.0;         // front linkage: likewise
  DraftControl draft_control;        // three-point hitch: when enabled, it sets the lift instead
};

// What the tractor carries besides its own (ballasted) mass: mounted implements on its linkages,
// and the static load of a trailer on its drawbar hitch. All of it enters the static start.
struct Equipment {
  const ImplementSpec* rear_implement = nullptr;   // on the three-point hitch (copied)
  const ImplementSpec* front_implement = nullptr;  // on the front linkage (copied)
  double rear_initial_lift_m = 0.0;                // lift at the start
  double front_initial_lift_m = 0.0;
  double hitch_static_load_N = 0.0;  // a trailer's vertical load on the drawbar hitch at rest (downward); >= 0
};

// The axle's tyre model: its own, or the project's default (tyre::default_model).
const tyre::ModelInfo& tyre_model_of(const AxleSpec& axle);
// Whether the axle's tyres are tabulated (tyre/tyre_map.h) or their model evaluated at every step:
// `tyre_map: on`, or `auto` with a model slow enough to tabulate.
bool uses_tyre_map(const AxleSpec& axle);

class Tractor {
 public:
  // Builds bodies, joint, tyre models (one per axle and soil of the terrain), maps and tables,
  // and places the tractor in static equilibrium on the terrain at the placement (loads,
  // penetrations, attitude and, at rest, the tread springs' pre-load; see the .cpp).
  // Maps come from `maps` (the run's or the study's store), or are built for this tractor alone
  // when it is null. Throws std::invalid_argument for a spec or tyre outside the rules of its file
  // (vehicle/tractor_spec_fields.h, tyre/tyre_spec_fields.h), or a terrain whose zones name no soil.
  Tractor(sim::World& world, const sim::Terrain& terrain, const TractorSpec& spec, const tyre::TyreSpec& front_tyre,
          const tyre::TyreSpec& rear_tyre, const Placement& placement = {}, TyreMapCache* maps = nullptr,
          const Equipment& equipment = {});
  ~Tractor();
  Tractor(const Tractor&) = delete;
  Tractor& operator=(const Tractor&) = delete;

  // One step: forces and wheel spin (apply_forces), the ODE step, checks (finish_step).
  // Returns false once the run has stopped (a hull point on the ground, or numerical trouble in the bodies).
  bool step(const TractorControls& c);
  void apply_forces(const TractorControls& c);
  bool finish_step();

  bool stopped() const { return stopped_; }
  const sim::EventLog& events() const { return events_; }
  double time_s() const { return world_.time_s(); }

  void set_drawbar(const DrawbarSpec& d) { drawbar_ = d; }
  const DrawbarSpec& drawbar() const { return drawbar_; }
  double drawbar_force_N() const { return drawbar_force_; }  // signed along the heading (< 0 resisting)

  const WheelGround& wheel(Wheel w) const { return *wheels_[w]; }
  // Terrain memory for every wheel (WheelGround::set_soil_state); nullptr turns it off.
  void set_soil_state(sim::SoilState* state) {
    for (auto& w : wheels_) w->set_soil_state(state);
  }
  double wheel_speed_radps(Wheel w) const { return omega_[w]; }
  double static_wheel_load_N(Wheel w) const { return static_load_[w]; }
  const Driveline& driveline() const { return driveline_; }
  double steer_angle_rad() const { return steering_.angle_rad(); }
  WheelSteer wheel_steer() const { return wheel_steer_; }

  Eigen::Vector3d hitch_world() const;       // the drawbar hitch point (spec hitch_x_m, hitch_height_m)
  Eigen::Vector3d position() const;          // of the chassis body's centre of mass
  Eigen::Vector3d cg_position() const;       // of the whole tractor
  Eigen::Vector3d velocity() const;          // of the chassis centre of mass
  Eigen::Matrix3d rotation() const;          // chassis axes in the world
  Eigen::Vector3d angular_velocity() const;  // chassis, world frame
  double forward_speed_mps() const;          // chassis velocity along its x
  double yaw_rate_radps() const;             // about the world z
  double front_axle_angle_rad() const;       // oscillation relative to the chassis
  double tilt_from_normal_rad() const;       // chassis z against the ground normal

  const TractorSpec& spec() const { return spec_; }
  // The tractor with its ballast (not its implements): mass, centre of mass, inertia.
  const MassProperties& mass_properties() const { return body_; }
  // A mounted implement on that linkage, or nullptr.
  const MountedImplement* implement(Mount mount) const {
    return (mount == Mount::rear ? rear_implement_ : front_implement_).get();
  }
  dBodyID chassis_body() const { return chassis_; }
  const tyre::TyreModel& model(Axle axle, int soil) const;  // the one the wheels use, maybe a map
  const tyre::TyreModel& direct_model(Axle axle, int soil) const;

  // The chassis tilt past which a rollover event is recorded (once; 60 deg: well past the tipping
  // point of any tractor of this class, static angles 30-45 deg). The run goes on to the hull's
  // first ground contact, which stops it (frame_ground_contact).
  static constexpr double kRolloverTiltRad = 1.0471975511965976;

  // The hull points (HullSpec) by part, in the chassis body's frame, and their names.
  static constexpr int kHullPoints = 6;
  static constexpr std::string_view kHullPartNames[kHullPoints] = {"bonnet front left", "bonnet front right",
                                                                   "mudguard left",     "mudguard right",
                                                                   "ROPS top left",     "ROPS top right"};
  Eigen::Vector3d hull_point_world(int k) const;

 private:
  // Moves the bodies from the design pose (origin, r: the vehicle frame on the ground at the
  // placement) into static equilibrium on the terrain and, at rest, pre-loads the tread springs.
  void start_in_static_equilibrium(const Eigen::Vector3d& origin, const Eigen::Matrix3d& r, bool at_rest);

  sim::World& world_;
  const sim::Terrain& terrain_;
  TractorSpec spec_;
  dBodyID chassis_ = nullptr;
  dBodyID axle_ = nullptr;
  dJointID pivot_ = nullptr;
  double mass_chassis_ = 0.0;
  MassProperties body_;  // the tractor with its ballast
  // What the chassis carries at the start besides its own mass (implements, a trailer's hitch load
  // as its mass equivalent), in the vehicle frame: the static start's extra weights.
  struct CarriedWeight {
    double mass_kg;
    Eigen::Vector3d at_vehicle;
  };
  std::vector<CarriedWeight> carried_;
  std::unique_ptr<MountedImplement> rear_implement_, front_implement_;
  Eigen::Vector3d chassis_cg_vehicle_, axle_cg_vehicle_;

  // [index(axle) * soils + soil]
  std::size_t model_slot(Axle axle, int soil) const {
    return index(axle) * static_cast<std::size_t>(soil_count_) + static_cast<std::size_t>(soil);
  }
  // The body a wheel's forces act on: the front axle carries the front wheels, the chassis the rear.
  dBodyID carrier(Wheel w) const { return is_front(w) ? axle_ : chassis_; }

  std::vector<std::unique_ptr<tyre::TyreModel>> direct_models_;  // [model_slot]
  std::vector<std::shared_ptr<const TyreMap>> maps_;             // same index, null when direct; shared through the TyreMapCache
  PerWheel<std::unique_ptr<WheelGround>> wheels_;
  PerWheel<Eigen::Vector3d> wheel_local_;  // wheel centres in the carrier body's frame
  PerWheel<double> omega_{};
  PerWheel<double> inertia_{};
  PerWheel<double> static_load_{};
  PerWheel<WheelCoupling> coupling_{};
  PerWheel<double> omega_new_{};
  Eigen::Vector3d hitch_local_;
  std::array<Eigen::Vector3d, kHullPoints> hull_local_;
  bool rolled_over_ = false;

  Driveline driveline_;
  Steering steering_;
  WheelSteer wheel_steer_;
  DrawbarSpec drawbar_;
  double drawbar_force_ = 0.0;
  sim::EventLog events_;
  bool stopped_ = false;
  int soil_count_ = 1;
};

}  // namespace offroad::vehicle
