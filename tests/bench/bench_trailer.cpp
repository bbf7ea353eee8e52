// Real-time factor of the tractor with the shipped trailer (scenarios/trailers/farm-trailer-5t: one
// more body, a ball joint and two more wheels) against the tractor alone, in the run of
// bench_vehicle.cpp (20 s straight-and-turn at 1 kHz on the Table 4.1 sandy loam, gear 5, full
// throttle), with the default tyres (spoke, tabulated) and with Jurkat-Brady called directly (where
// the tyre costs least and the ODE step weighs most). Building the tractor, the trailer and the maps
// is set-up and is not timed. Target (issue 13): tractor + trailer >= 0.6 of the tractor alone.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "scenarios/spec/trailer_file.h"
#include "sim/terrain.h"
#include "sim/world.h"
#include "tests/support/shipped.h"
#include "tyre/model_registry.h"
#include "tests/bench/vehicle_manoeuvre.h"
#include "vehicle/tractor.h"
#include "vehicle/trailer.h"

namespace {

using namespace offroad;

using bench::controls_at;
using bench::kRunSeconds;

void run(benchmark::State& state, const char* model, vehicle::TyreMapMode map, bool with_trailer) {
  const scenarios::TractorWithTyres& base = offroad::test::shipped_tractor("default-2wd");
  static const scenarios::TrailerWithTyre trailer_file = scenarios::load_trailer_with_tyre("farm-trailer-5t");
  vehicle::TractorSpec spec = base.tractor;
  vehicle::TrailerSpec trailer_spec = trailer_file.trailer;
  if (model != nullptr) {
    spec.front.tyre_model = spec.rear.tyre_model = trailer_spec.axle.tyre_model = tyre::find_model(model);
    spec.front.tyre_map = spec.rear.tyre_map = trailer_spec.axle.tyre_map = map;
  }
  const sim::Terrain terrain = sim::Terrain::flat({offroad::test::table41_soil()});
  vehicle::TyreMapCache maps;  // the maps built once, as a run's store does
  using clock = std::chrono::steady_clock;
  double total_seconds = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    auto world = std::make_unique<sim::World>();
    vehicle::Equipment equipment;
    if (with_trailer) equipment.hitch_static_load_N = vehicle::static_hitch_load_N(trailer_spec, world->gravity().norm());
    auto tractor = std::make_unique<vehicle::Tractor>(*world, terrain, spec, base.front_tyre, base.rear_tyre,
                                                      vehicle::Placement{0, 0, 0, 2.0}, &maps, equipment);
    std::unique_ptr<vehicle::Trailer> trailer;
    if (with_trailer) trailer = std::make_unique<vehicle::Trailer>(*world, terrain, trailer_spec, trailer_file.tyre, *tractor, &maps);
    state.ResumeTiming();
    const auto start = clock::now();
    const int steps = static_cast<int>(std::lround(kRunSeconds / world->step_s()));
    for (int i = 0; i < steps; ++i) {
      tractor->apply_forces(controls_at(i * world->step_s()));
      if (trailer) trailer->apply_forces(0.0);
      world->step();
      tractor->finish_step();
      if (trailer) trailer->finish_step();
    }
    total_seconds += std::chrono::duration<double>(clock::now() - start).count();
    benchmark::DoNotOptimize(tractor->position());
    state.PauseTiming();
    trailer.reset();
    tractor.reset();
    world.reset();
    state.ResumeTiming();
  }
  state.counters["rtf"] = kRunSeconds * static_cast<double>(state.iterations()) / total_seconds;
  state.counters["us_per_step"] = 1e6 * total_seconds / (static_cast<double>(state.iterations()) * kRunSeconds * 1000.0);
}

BENCHMARK_CAPTURE(run, trailer_spoke_map_alone, nullptr, vehicle::TyreMapMode::automatic, false)
    ->Unit(benchmark::kMillisecond)->Iterations(2)->Repetitions(5);
BENCHMARK_CAPTURE(run, trailer_spoke_map_with, nullptr, vehicle::TyreMapMode::automatic, true)
    ->Unit(benchmark::kMillisecond)->Iterations(2)->Repetitions(5);
BENCHMARK_CAPTURE(run, trailer_jurkat_brady_alone, "jurkat-brady", vehicle::TyreMapMode::off, false)
    ->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(5);
BENCHMARK_CAPTURE(run, trailer_jurkat_brady_with, "jurkat-brady", vehicle::TyreMapMode::off, true)
    ->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(5);

}  // namespace
