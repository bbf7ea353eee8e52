#include "sim/world.h"

#include <mutex>
#include <stdexcept>

namespace offroad::sim {

namespace {
std::mutex g_ode_mutex;
int g_world_count = 0;  // guarded by g_ode_mutex
}  // namespace

World::World(const WorldParams& params) : params_(params) {
  if (!(params.step_s > 0.0 && params.step_s <= 0.1)) throw std::invalid_argument("World: step_s must be in (0, 0.1] s");
  {
    std::lock_guard<std::mutex> lock(g_ode_mutex);
    if (g_world_count++ == 0) dInitODE2(0);
    // Each thread that steps a world needs ODE's per-thread data.
    dAllocateODEDataForThread(dAllocateMaskAll);
  }
  world_ = dWorldCreate();
  // Without one of its own a world steps on ODE's global default threading object, which two
  // worlds stepping at once on two threads corrupt (an assertion in ReleaseAJob, then abort).
  // A self-threaded implementation per world runs the step on the calling thread, as before.
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  if (threading_ == nullptr) {
    dWorldDestroy(world_);
    std::lock_guard<std::mutex> lock(g_ode_mutex);
    if (--g_world_count == 0) dCloseODE();
    throw std::runtime_error("World: ODE could not allocate a threading implementation");
  }
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  dWorldSetGravity(world_, params.gravity_mps2.x(), params.gravity_mps2.y(), params.gravity_mps2.z());
  dWorldSetERP(world_, params.erp);
  dWorldSetCFM(world_, params.cfm);
  dWorldSetAutoDisableFlag(world_, 0);  // a parked tractor must keep being simulated
}

World::~World() {
  dWorldDestroy(world_);
  dThreadingFreeImplementation(threading_);
  std::lock_guard<std::mutex> lock(g_ode_mutex);
  if (--g_world_count == 0) dCloseODE();
}

void World::set_gravity(const Eigen::Vector3d& g) {
  params_.gravity_mps2 = g;
  dWorldSetGravity(world_, g.x(), g.y(), g.z());
}

void World::step() {
  dWorldStep(world_, params_.step_s);
  ++steps_;
}

}  // namespace offroad::sim
