// A single-axle trailer in ODE: one rigid body (frame, body, drawbar, axle and payload; the wheel
// masses ride in it) joined to the tractor's chassis by a ball joint at the tractor's drawbar hitch
// point. Its two wheels are spin states, like the tractor's (tractor.h): each wheel's WheelGround
// calls its tyre model every step on the same terrain and the same terrain memory as the tractor's
// wheels, and its spin is stepped implicitly with the tyre torque and a Coulomb brake. The trailer
// has no drive: its draft on the tractor is what its wheels' ground forces make, carried through
// the joint.
//
// Stepping with a trailer (scenarios/run/run_loop.cpp): tractor.apply_forces, trailer.apply_forces,
// the one world step, tractor.finish_step, trailer.finish_step.
#pragma once

#include <ode/ode.h>

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "sim/events.h"
#include "sim/terrain.h"
#include "sim/world.h"
#include "tyre/tyre_model.h"
#include "tyre/tyre_spec.h"
#include "vehicle/tractor.h"
#include "vehicle/trailer_spec.h"
#include "vehicle/wheel_ground.h"

namespace offroad::vehicle {

enum class TrailerWheel : int { left, right };
inline constexpr std::array<TrailerWheel, 2> all_trailer_wheels{TrailerWheel::left, TrailerWheel::right};
constexpr std::size_t index(TrailerWheel w) { return static_cast<std::size_t>(w); }

// The outputs' short names, "tl" and "tr": none of the tractor's (vehicle/wheel.h).
constexpr const char* name(TrailerWheel w) { return w == TrailerWheel::left ? "tl" : "tr"; }
constexpr const char* label(TrailerWheel w) { return w == TrailerWheel::left ? "trailer left" : "trailer right"; }

// The trailer's events live in its own log (Trailer::events), apart from the tractor's; there a
// wheel number is a trailer wheel's (these two convert), never a tractor wheel's.
constexpr int event_number(TrailerWheel w) { return static_cast<int>(w); }
constexpr std::optional<TrailerWheel> trailer_event_wheel(int number) {
  if (number < 0 || number > 1) return std::nullopt;
  return static_cast<TrailerWheel>(number);
}

class Trailer {
 public:
  // Builds the body, the ball joint to `tractor`'s chassis at its hitch point, the tyre models (one
  // per soil of the terrain; tabulated as uses_tyre_map says, from `maps` when given) and the two
  // wheels, and places the trailer in line behind the tractor as it stands, hitch eye on the hitch
  // point, each wheel at its static penetration for the axle load of the trailer's moment balance
  // (start_pose in the .cpp), moving at the tractor's velocity. Throws std::invalid_argument for a
  // spec or tyre outside its file's rules.
  Trailer(sim::World& world, const sim::Terrain& terrain, const TrailerSpec& spec, const tyre::TyreSpec& tyre,
          const Tractor& tractor, TyreMapCache* maps = nullptr);
  ~Trailer();
  Trailer(const Trailer&) = delete;
  Trailer& operator=(const Trailer&) = delete;

  // brake: 0..1 of the brake capacity on both wheels.
  void apply_forces(double brake);
  // Checks after the world step; false once the trailer has stopped the run (numerical trouble,
  // rollover of the trailer).
  bool finish_step();
  bool stopped() const { return stopped_; }
  const sim::EventLog& events() const { return events_; }

  void set_soil_state(sim::SoilState* state) {
    for (auto& w : wheels_) w->set_soil_state(state);
  }

  const WheelGround& wheel(TrailerWheel w) const { return *wheels_[index(w)]; }
  double wheel_speed_radps(TrailerWheel w) const { return omega_[index(w)]; }
  double brake_torque_Nm(TrailerWheel w) const { return brake_torque_[index(w)]; }  // on the wheel, signed
  double static_wheel_load_N() const { return static_wheel_load_; }  // each wheel, level ground
  double static_hitch_load_N() const { return static_hitch_load_; }  // vertical, on the tractor's hitch

  // The joint's force on the trailer over the last step (world frame): > 0 along the tractor's x
  // when the tractor pulls; z > 0 when the tractor carries the trailer's nose.
  Eigen::Vector3d hitch_force_world() const;
  // Tractor heading minus trailer heading (horizontal), in (-pi, pi]: > 0 when the tractor has
  // turned left of the trailer.
  double articulation_angle_rad() const;

  Eigen::Vector3d position() const;  // of the body's centre of mass
  Eigen::Vector3d velocity() const;
  Eigen::Matrix3d rotation() const;
  Eigen::Vector3d axle_centre_world() const;  // the middle of the two wheel centres
  double heading_rad() const;
  dBodyID body() const { return body_; }
  const TrailerSpec& spec() const { return spec_; }
  const MassProperties& mass() const { return mass_; }
  const tyre::TyreModel& direct_model(int soil) const { return *direct_models_[static_cast<std::size_t>(soil)]; }

 private:
  void start_pose(const Tractor& tractor);

  sim::World& world_;
  const sim::Terrain& terrain_;
  TrailerSpec spec_;
  MassProperties mass_;
  dBodyID body_ = nullptr;
  dJointID hitch_ = nullptr;
  dBodyID tractor_chassis_ = nullptr;
  dJointFeedback feedback_{};
  std::vector<std::unique_ptr<tyre::TyreModel>> direct_models_;  // per soil
  std::vector<std::shared_ptr<const TyreMap>> maps_;             // per soil, null when direct
  std::array<std::unique_ptr<WheelGround>, 2> wheels_;
  std::array<Eigen::Vector3d, 2> wheel_local_;  // wheel centres in the body frame
  Eigen::Vector3d eye_local_;
  std::array<double, 2> omega_{};
  std::array<double, 2> brake_torque_{};
  double static_wheel_load_ = 0.0, static_hitch_load_ = 0.0;
  sim::EventLog events_;
  bool stopped_ = false;
};

}  // namespace offroad::vehicle
