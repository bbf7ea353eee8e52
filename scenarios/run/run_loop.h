// The run loop: it steps a compiled scenario's tractor at the fixed step with the scenario's
// controls, and does nothing else. Everything a run produces (metrics, events and stop rules, the
// time series, video frames, the progress line, files) is an observer: the loop measures the state
// once after each step and hands it to each observer in order, and an observer may ask to stop.
//
// One step, in order (docs/architecture.md, "The run loop"):
//   controls at t (drivers or input timelines)  ->  before_step (a video frame when one is due)
//   Tractor::step  ->  measure the state at t + dt  ->  after_step (metrics, cone hits, stop rules, state events)
//   at the output rate and at the last step: the lateral acceleration over the row interval, on_row
// At the end: finish (each observer adds to the summary), the tractor's own events merged in time
// order, then close (observers put their outputs in place, once the summary is whole).
#pragma once

#include <memory>

#include <atomic>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "scenarios/run/drivers.h"
#include "scenarios/run/run_summary.h"
#include "scenarios/spec/compiled_scenario.h"
#include "sim/terrain.h"
#include "sim/world.h"
#include "sim/soil_state.h"
#include "vehicle/tractor.h"
#include "vehicle/trailer.h"
#include "vehicle/wheel_ground.h"

namespace offroad::scenarios {

// The simulated things of one run, made from a compiled scenario: the terrain, the ODE world and
// the tractor placed at the scenario's start. Maps come from `maps` (the run's or study's store).
class Simulation {
 public:
  Simulation(const CompiledScenario& compiled, vehicle::TyreMapCache* maps);
  const CompiledScenario& compiled() const { return compiled_; }
  const Scenario& scenario() const { return compiled_.scenario; }
  const sim::Terrain& terrain() const { return terrain_; }
  vehicle::Tractor& tractor() { return tractor_; }
  const vehicle::Tractor& tractor() const { return tractor_; }
  // The trailer on the tractor's hitch (the scenario's `trailer:`), else nullptr.
  vehicle::Trailer* trailer() { return trailer_.get(); }
  const vehicle::Trailer* trailer() const { return trailer_.get(); }
  // The soil's memory (terrain.memory on and a soft soil somewhere), else nullptr.
  const sim::SoilState* soil_state() const { return soil_state_.get(); }
  // Gravity in the world frame (it turns on a tilt table).
  Eigen::Vector3d gravity() const { return world_.gravity(); }
  // A tilt table: turns gravity to the platform's angle at `time_s` (scenarios/run/tilt_table.h)
  // and returns that angle; 0 and nothing changed on any other terrain.
  double tilt_platform(double time_s);

  // One step of everything: the tractor alone is Tractor::step; with a trailer, both bodies' forces,
  // the one world step, both checks. False once either has stopped the run.
  bool step(const vehicle::TractorControls& controls, double trailer_brake);

 private:
  const CompiledScenario& compiled_;
  sim::Terrain terrain_;
  sim::World world_;
  double g_mps2_;  // gravity's magnitude, which a tilt table turns
  vehicle::Tractor tractor_;
  std::unique_ptr<vehicle::Trailer> trailer_;
  std::unique_ptr<sim::SoilState> soil_state_;
};

// The state after a step, measured once for every observer (SI; angles in rad).
struct StepState {
  const vehicle::Tractor* tractor = nullptr;
  const vehicle::TractorControls* controls = nullptr;  // the controls of the step just taken
  double time_s = 0.0;     // before_step: the step's start; afterwards: its end
  double dt_s = 0.0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // of the chassis, world frame
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector2d rear_axle_xy = Eigen::Vector2d::Zero();
  double heading_rad = 0.0, roll_rad = 0.0, pitch_rad = 0.0, yaw_rate_radps = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // of the chassis centre of mass, world frame
  double forward_mps = 0.0, lateral_mps = 0.0;  // chassis velocity along its x and y axes
  double speed_over_ground_mps = 0.0;           // |velocity|
  // Horizontal (normal to gravity) velocity along the fall line under the chassis, the direction in
  // which the ground's normal leans away from gravity's; 0 on level ground.
  double downhill_mps = 0.0;
  double platform_angle_rad = 0.0;  // a tilt table's angle during the step; 0 on any other terrain
  double steer_rad = 0.0;     // the steering's mean front wheel angle, > 0 left
  double rear_slip = 0.0;                       // mean of the rear wheels' slip
  double rear_rim_speed_mps = 0.0;              // mean of the rear wheels' spin times their unloaded radius
  vehicle::PerWheel<double> wheel_load_N{};     // Fz in the tyre frame; 0 out of contact
  vehicle::PerWheel<bool> in_contact{};         // each wheel on the ground
  // Terrain memory: whether the run keeps it, and the rut each wheel leaves behind it (NaN before
  // its first on soft soil, or without memory).
  bool memory = false;
  vehicle::PerWheel<double> rut_left_m{};
  vehicle::PerWheel<double> rolling_resistance_N{};  // each wheel's compaction resistance (in its Fx)
  bool has_course = false;                      // a course centreline to measure against
  double path_deviation_m = 0.0;                // from it, > 0 left; 0 without one
  double lateral_acceleration_mps2 = 0.0;       // over the last row interval (updated at rows)
  // With a trailer (else null and zeros): the hitch's force on the trailer along and across the
  // tractor's heading (> 0: the tractor pulls it forward, to its left) and vertical (> 0: the
  // tractor carries it), the articulation (Trailer::articulation_angle_rad), and the trailer axle's
  // centre.
  const vehicle::Trailer* trailer = nullptr;
  double hitch_pull_N = 0.0, hitch_lateral_N = 0.0, hitch_vertical_N = 0.0;
  double articulation_rad = 0.0;
  Eigen::Vector2d trailer_axle_xy = Eigen::Vector2d::Zero();
};

struct StopRequest {
  bool stop = false;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void before_step(const StepState&, const RunSummary&) {}
  // May record events and metrics, set summary.stop_reason and ask to stop.
  virtual void after_step(const StepState&, RunSummary&, StopRequest&) {}
  virtual void on_row(const StepState&) {}
  virtual void finish(const StepState&, RunSummary&) {}
  virtual void close(const RunSummary&) {}
};

// The controls a scenario gives at each time: its drivers where enabled, its input timelines
// otherwise; a drawbar pull timeline is applied to the tractor here.
class ScenarioControls {
 public:
  ScenarioControls(const CompiledScenario& compiled, vehicle::Tractor& tractor);
  const vehicle::TractorControls& at(double time_s, double dt_s);
  double trailer_brake() const { return trailer_brake_; }  // of the last at(): inputs.trailer_brake

 private:
  const Scenario& s_;
  vehicle::Tractor& tractor_;
  SpeedController speed_;
  std::optional<PathFollower> follower_;
  int default_gear_ = 1;
  vehicle::DrawbarSpec drawbar_;
  vehicle::TractorControls controls_;
  double trailer_brake_ = 0.0;
};

// The rear axle's centre (x, y) and the chassis heading, roll and pitch: the measures the metrics,
// the time series and the drivers share.
Eigen::Vector2d rear_axle_xy(const vehicle::Tractor& tractor);
double heading_rad(const vehicle::Tractor& tractor);

// The highest speed the scenario asks for: its initial speed or its speed driver's highest target
// (the default gear is chosen for it, the video's terrain reaches as far as it goes).
double highest_target_speed_mps(const Scenario& s);

// Runs to the end of time, a stop request or the interrupt flag. Observers are called in order.
RunSummary run_loop(Simulation& simulation, const std::vector<RunObserver*>& observers,
                    const std::atomic<bool>* interrupt = nullptr);

}  // namespace offroad::scenarios
