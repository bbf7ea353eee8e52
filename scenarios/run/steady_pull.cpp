#include "scenarios/run/steady_pull.h"

#include <cmath>

#include "sim/terrain.h"
#include "sim/world.h"
#include "tyre/slip_kinematics.h"

namespace offroad::scenarios {

vehicle::TractorControls constant_pull(vehicle::Tractor& tractor, double pull_N, bool front_drive) {
  vehicle::DrawbarSpec d;
  d.kind = vehicle::DrawbarKind::constant;
  d.pull_N = pull_N;
  tractor.set_drawbar(d);
  vehicle::TractorControls c;
  c.drive.gear = 3;
  c.drive.throttle = 1.0;
  c.drive.front_drive = front_drive;
  return c;
}

SteadyPull run_steady_pull(const vehicle::TractorSpec& spec, const tyre::TyreSpec& front_tyre,
                           const tyre::TyreSpec& rear_tyre, const tyre::Soil& soil, const SteadyPullCase& c) {
  sim::World world;
  const sim::Terrain terrain = sim::Terrain::flat({soil});
  vehicle::Tractor tractor(world, terrain, spec, front_tyre, rear_tyre, vehicle::Placement{0, 0, 0, c.start_speed_mps});
  const vehicle::TractorControls controls = constant_pull(tractor, c.pull_N, c.front_drive);
  const int total = static_cast<int>(std::lround(c.run_s / world.step_s()));
  const int from = total - static_cast<int>(std::lround(c.average_s / world.step_s()));
  SteadyPull m;
  int samples = 0, step = 0;
  for (; step < total; ++step) {
    if (!tractor.step(controls)) break;
    if (step < from) continue;
    ++samples;
    m.speed_mps += tractor.forward_speed_mps();
    m.pull_N += -tractor.drawbar_force_N();
    for (vehicle::Wheel i : vehicle::all_wheels) {
      const vehicle::WheelForces& f = tractor.wheel(i).forces();
      SteadyWheel& w = m.wheel[i];
      // The vehicle's slip is against the free-rolling radius; the model's against the unloaded one.
      w.slip += tyre::slip_at_radius(f.slip, tractor.wheel(i).params().rolling_radius_m,
                                     tractor.wheel(i).params().unloaded_radius_m);
      w.fx_N += f.force_tyre_frame.x();
      w.fz_N += f.force_tyre_frame.z();
      w.rolling_resistance_N += f.rolling_resistance_N;
      w.tyre_torque_Nm += f.tyre_torque_Nm;
      w.drive_torque_Nm += tractor.driveline().state().drive_torque_Nm[i];
      w.omega_radps += tractor.wheel_speed_radps(i);
      w.rim_speed_mps += tractor.wheel_speed_radps(i) * tractor.wheel(i).params().unloaded_radius_m;
      w.contact_speed_mps += f.forward_speed_mps;
    }
  }
  m.completed = step == total && !tractor.stopped() &&
                tractor.events().count(sim::EventKind::numerical_trouble) == 0;
  const double n = samples > 0 ? 1.0 / samples : 0.0;
  m.speed_mps *= n;
  m.pull_N *= n;
  for (SteadyWheel& w : m.wheel) {
    for (double* q : {&w.slip, &w.fx_N, &w.fz_N, &w.rolling_resistance_N, &w.tyre_torque_Nm, &w.drive_torque_Nm,
                      &w.omega_radps, &w.rim_speed_mps, &w.contact_speed_mps})
      *q *= n;
  }
  return m;
}

}  // namespace offroad::scenarios
