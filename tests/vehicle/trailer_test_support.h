// The tractor with the shipped trailer (scenarios/trailers/farm-trailer-5t) on its hitch, stepped
// as the run loop steps them (scenarios/run/run_loop.cpp, Simulation::step).
#pragma once

#include <functional>
#include <memory>

#include "scenarios/spec/trailer_file.h"
#include "tests/vehicle/vehicle_test_support.h"
#include "vehicle/trailer.h"

namespace offroad::test {

inline const scenarios::TrailerWithTyre& shipped_trailer() {
  static const scenarios::TrailerWithTyre t = scenarios::load_trailer_with_tyre("farm-trailer-5t");
  return t;
}

struct TrailerRig {
  sim::World world;
  sim::Terrain terrain;
  std::unique_ptr<vehicle::Tractor> tractor;
  std::unique_ptr<vehicle::Trailer> trailer;  // null: the tractor alone

  TrailerRig(sim::Terrain t, const vehicle::TractorSpec& spec, const vehicle::TrailerSpec* trailer_spec,
             const vehicle::Placement& p = {}, sim::WorldParams wp = {})
      : world(wp), terrain(std::move(t)) {
    // The tractor's static start carries the trailer's nose (the trailer's own moment balance).
    vehicle::Equipment equipment;
    if (trailer_spec != nullptr) equipment.hitch_static_load_N = vehicle::static_hitch_load_N(*trailer_spec, world.gravity().norm());
    tractor = std::make_unique<vehicle::Tractor>(world, terrain, spec, default_tractor().front_tyre,
                                                 default_tractor().rear_tyre, p, nullptr, equipment);
    if (trailer_spec != nullptr)
      trailer = std::make_unique<vehicle::Trailer>(world, terrain, *trailer_spec, shipped_trailer().tyre, *tractor);
  }
  bool step(const vehicle::TractorControls& c, double trailer_brake = 0.0) {
    if (!trailer) return tractor->step(c);
    tractor->apply_forces(c);
    trailer->apply_forces(trailer_brake);
    world.step();
    const bool a = tractor->finish_step();
    const bool b = trailer->finish_step();
    return a && b;
  }
  // Runs for `seconds`; stops early if the run stops. Returns the steps taken.
  int run(double seconds, const vehicle::TractorControls& c, double trailer_brake = 0.0,
          const std::function<void()>& each = nullptr) {
    const int n = static_cast<int>(std::lround(seconds / world.step_s()));
    for (int i = 0; i < n; ++i) {
      if (!step(c, trailer_brake)) return i;
      if (each) each();
    }
    return n;
  }
};

}  // namespace offroad::test
