// The ODE world: library lifecycle, the world object and a fixed-step clock.
// dInitODE2 runs when the first World is made and dCloseODE when the last one goes, so any number
// of worlds (one per run of a sweep, one thread each) share one initialisation. Time is kept as a
// step count, so that t = n * dt exactly and a run is reproducible to the bit.
#pragma once

#include <ode/ode.h>

#include <cstdint>

#include <Eigen/Dense>

namespace offroad::sim {

struct WorldParams {
  double step_s = 1.0e-3;                     // dt, fixed step; in (0, 0.1]
  Eigen::Vector3d gravity_mps2{0.0, 0.0, -9.81};  // g in the world frame (z up)
  double erp = 0.2;                           // ODE error reduction of joints; in (0, 1)
  double cfm = 1.0e-10;                       // ODE constraint force mixing (softness of joints); >= 0
};

class World {
 public:
  explicit World(const WorldParams& params = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  dWorldID id() const { return world_; }
  double step_s() const { return params_.step_s; }
  double time_s() const { return static_cast<double>(steps_) * params_.step_s; }
  std::int64_t steps() const { return steps_; }

  // Gravity may change during a run (a tilt table turns it instead of the ground).
  void set_gravity(const Eigen::Vector3d& g_world);
  Eigen::Vector3d gravity() const { return params_.gravity_mps2; }

  // Integrates the bodies over one step (dWorldStep, the exact LCP solver: the vehicle has two
  // bodies and one joint, so the iterative QuickStep would save nothing).
  void step();

 private:
  WorldParams params_;
  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;  // this world's own (see World::World)
  std::int64_t steps_ = 0;
};

}  // namespace offroad::sim
