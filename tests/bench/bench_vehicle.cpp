// Real-time factor of a 20 s straight-and-turn run of the default tractor at 1 kHz on one core,
// for each tyre model (both axles), on the Table 4.1 sandy loam. Slow models (extended, spoke)
// run through the per-axle TyreMap, as the default tractor does; building the maps is set-up and
// is not timed. Counters: rtf = simulated seconds per wall-clock second; ode_share = fraction of
// the step spent in dWorldStep. Targets: spoke >= 20x, extended >= 100x, empirical >= 300x.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "tests/support/shipped.h"
#include "sim/terrain.h"
#include "sim/world.h"
#include "tyre/model_registry.h"
#include "tests/bench/vehicle_manoeuvre.h"
#include "vehicle/tractor.h"

namespace {

using namespace offroad;

using bench::controls_at;
using bench::kRunSeconds;

void run(benchmark::State& state, const char* model, vehicle::TyreMapMode map) {
  if (tyre::find_model(model) == nullptr) {
    state.SkipWithError("model not registered");
    return;
  }
  const scenarios::TractorWithTyres& base = offroad::test::shipped_tractor("default-2wd");
  vehicle::TractorSpec spec = base.tractor;
  spec.front.tyre_model = spec.rear.tyre_model = tyre::find_model(model);
  spec.front.tyre_map = spec.rear.tyre_map = map;
  const sim::Terrain terrain = sim::Terrain::flat({offroad::test::table41_soil()});
  using clock = std::chrono::steady_clock;
  double ode_seconds = 0.0, total_seconds = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    auto world = std::make_unique<sim::World>();
    auto tractor = std::make_unique<vehicle::Tractor>(*world, terrain, spec, base.front_tyre, base.rear_tyre,
                                                      vehicle::Placement{0, 0, 0, 2.0});
    state.ResumeTiming();
    const auto start = clock::now();
    const int steps = static_cast<int>(std::lround(kRunSeconds / world->step_s()));
    for (int i = 0; i < steps; ++i) {
      tractor->apply_forces(controls_at(i * world->step_s()));
      const auto t0 = clock::now();
      world->step();
      ode_seconds += std::chrono::duration<double>(clock::now() - t0).count();
      tractor->finish_step();
    }
    total_seconds += std::chrono::duration<double>(clock::now() - start).count();
    benchmark::DoNotOptimize(tractor->position());
    state.PauseTiming();
    tractor.reset();
    world.reset();
    state.ResumeTiming();
  }
  state.counters["rtf"] = kRunSeconds * static_cast<double>(state.iterations()) / total_seconds;
  state.counters["ode_share"] = ode_seconds / total_seconds;
  state.counters["us_per_step"] = 1e6 * total_seconds / (static_cast<double>(state.iterations()) * kRunSeconds * 1000.0);
}

BENCHMARK_CAPTURE(run, empirical, "empirical", vehicle::TyreMapMode::off)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(run, jurkat_brady, "jurkat-brady", vehicle::TyreMapMode::off)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(run, extended_map, "extended", vehicle::TyreMapMode::automatic)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(run, extended_direct, "extended", vehicle::TyreMapMode::off)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(run, spoke_map, "spoke", vehicle::TyreMapMode::automatic)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(run, spoke_direct, "spoke", vehicle::TyreMapMode::off)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
