// Cases per minute of a small sweep: 8 cases of the shipped stall_in_turn scenario shortened to
// 5 s, drawbar pulls 0 to 7 kN on the Table 4.1 loam (none stalls, so the cases are of one length
// and the threads share the work evenly). Counter cases_per_min, wall clock.
//   threads/1, threads/2  run_cases on 1 and 2 threads with the tyre maps already built, as every
//                         case after the first few of a sweep finds them. Target: 2 threads >= 1.8x.
//   uncached              1 thread, each case with a map store of its own (built afresh): what every
//                         case cost before the store, for comparison.
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true for medians.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "scenarios/commands/study_plots.h"
#include "scenarios/run/study_run.h"
#include "scenarios/spec/study_file.h"
#include "vehicle/wheel_ground.h"

namespace {

using namespace offroad;

struct SmallSweep {
  scenarios::Study study;
  std::vector<std::size_t> numbers;
  std::vector<scenarios::CompiledScenario> scenarios;
};

const SmallSweep& small_sweep() {
  static const SmallSweep sweep = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("offroad-bench-study-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto file = dir / "bench.yaml";
    std::ofstream(file) << "kind: study\nname: bench\nscenario: " << OFFROAD_SOURCE_DIR
                        << "/scenarios/stall_in_turn.yaml\nset:\n  duration: 5 s\n"
                           "grid:\n  inputs.drawbar_pull: [0 kN, 1 kN, 2 kN, 3 kN, 4 kN, 5 kN, 6 kN, 7 kN]\n";
    SmallSweep s;
    s.study = scenarios::load_study(file.string());
    s.numbers = scenarios::shard_cases(s.study.case_count(), scenarios::Shard{});
    s.scenarios = scenarios::compile_cases(s.study, s.numbers);
    std::filesystem::remove_all(dir);
    return s;
  }();
  return sweep;
}

void threads(benchmark::State& state) {
  const SmallSweep& s = small_sweep();
  scenarios::RunCasesOptions o;
  o.jobs = static_cast<int>(state.range(0));
  vehicle::TyreMapCache maps;  // the study's store, as offroad sweep keeps it
  o.maps = &maps;
  scenarios::run_cases({s.scenarios.front()}, {1}, o);  // builds the maps once, untimed
  double wall_s = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(scenarios::run_cases(s.scenarios, s.numbers, o));
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  state.counters["cases_per_min"] = 60.0 * static_cast<double>(s.scenarios.size() * state.iterations()) / wall_s;
}

void uncached(benchmark::State& state) {
  const SmallSweep& s = small_sweep();
  double wall_s = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < s.scenarios.size(); ++i) {
      benchmark::DoNotOptimize(scenarios::run_scenario(s.scenarios[i], {}));  // a store of its own: built afresh
    }
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  state.counters["cases_per_min"] = 60.0 * static_cast<double>(s.scenarios.size() * state.iterations()) / wall_s;
}

}  // namespace

BENCHMARK(threads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(uncached)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
