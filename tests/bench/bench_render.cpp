// Rendering and encoding speed. Target (issue 6): the lane change with spoke tyres, 1280 x 720 at
// 30 fps, rendered and encoded at least twice as fast as real time, simulation included.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "render/renderer.h"
#include "scenarios/run/runner.h"
#include "scenarios/spec/compiled_scenario.h"

namespace {

using namespace offroad;

const std::string kLaneChange = std::string(OFFROAD_SOURCE_DIR) + "/scenarios/lane_change.yaml";

// The whole job: simulation, rendering, encoding. Counter `realtime_x`: simulated over wall seconds.
void lane_change_video(benchmark::State& state) {
  // 0: no anti-aliasing, 1: the edge filter, 2: 4x multisampling.
  const char* modes[] = {"none", "edge-filter", "multisample"};
  const scenarios::CompiledScenario s = scenarios::compile_scenario(kLaneChange, {{"video.antialiasing", modes[state.range(0)]}});
  scenarios::RunOptions o;
  o.video_path = (std::filesystem::temp_directory_path() / "offroad-bench-lane-change.mp4").string();
  double simulated = 0.0;
  for (auto _ : state) {
    const scenarios::RunSummary r = scenarios::run_scenario(s, o);
    simulated += r.end_time_s;
  }
  state.counters["realtime_x"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(lane_change_video)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// The simulation alone, for the share of the job it takes.
void lane_change_simulation(benchmark::State& state) {
  const scenarios::CompiledScenario s = scenarios::compile_scenario(kLaneChange);
  double simulated = 0.0;
  for (auto _ : state) simulated += scenarios::run_scenario(s, {}).end_time_s;
  state.counters["realtime_x"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(lane_change_simulation)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);

}  // namespace
