// Shared set-up of the vehicle tests: the shipped default tractor with its tyres, soils (the shipped
// ones, tests/support/shipped.h), and a way to run a tractor for a while.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "scenarios/run/steady_pull.h"
#include "scenarios/spec/tractor_file.h"
#include "sim/terrain.h"
#include "sim/world.h"
#include "tests/support/record.h"
#include "tests/support/shipped.h"
#include "tyre/model_registry.h"
#include "vehicle/tractor.h"

namespace offroad::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline const scenarios::TractorWithTyres& default_tractor() { return shipped_tractor("default-2wd"); }

// The default tractor with one tyre model on both axles.
inline vehicle::TractorSpec spec_with_model(const std::string& model, vehicle::TyreMapMode map = vehicle::TyreMapMode::off) {
  vehicle::TractorSpec s = default_tractor().tractor;
  const tyre::ModelInfo* info = tyre::find_model(model);
  if (info == nullptr) throw std::invalid_argument("no tyre model named '" + model + "'");
  s.front.tyre_model = s.rear.tyre_model = info;
  s.front.tyre_map = s.rear.tyre_map = map;
  return s;
}

// The straight pulls of the drawbar, front-drive and power-balance tests: the one constant-pull
// set-up, shared with the tractor claims of `offroad validate` (scenarios/run/steady_pull.h).
using scenarios::constant_pull;

struct Rig {
  sim::World world;
  sim::Terrain terrain;
  std::unique_ptr<vehicle::Tractor> tractor;

  Rig(sim::Terrain t, const vehicle::TractorSpec& spec, const vehicle::Placement& p = {}, sim::WorldParams wp = {},
      const vehicle::Equipment& equipment = {})
      : Rig(std::move(t), spec, default_tractor().front_tyre, default_tractor().rear_tyre, p, wp, equipment) {}
  Rig(sim::Terrain t, const vehicle::TractorSpec& spec, const tyre::TyreSpec& front_tyre, const tyre::TyreSpec& rear_tyre,
      const vehicle::Placement& p = {}, sim::WorldParams wp = {}, const vehicle::Equipment& equipment = {})
      : world(wp), terrain(std::move(t)) {
    tractor = std::make_unique<vehicle::Tractor>(world, terrain, spec, front_tyre, rear_tyre, p, nullptr, equipment);
  }
  // Runs for `seconds` with fixed controls; stops early if the run stops. Returns steps taken.
  int run(double seconds, const vehicle::TractorControls& c,
          const std::function<void(const vehicle::Tractor&)>& each = nullptr) {
    const int n = static_cast<int>(std::lround(seconds / world.step_s()));
    for (int i = 0; i < n; ++i) {
      if (!tractor->step(c)) return i;
      if (each) each(*tractor);
    }
    return n;
  }
};

}  // namespace offroad::test
