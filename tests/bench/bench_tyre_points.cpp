// tyre::evaluate_lines over 10^5 points of the extended model on a soft clay, the C++ loop that
// Python's offroad.tyre over the same points is measured against (issue 14: within 1.2x of it;
// tests/bench/bench_python_tyre.py times the Python side). The grid: 5 loads, outermost, 100 slips,
// 200 slip angles, innermost, so that each line of slip angles carries a warm start, as `offroad
// tyre` tabulates.
#include <benchmark/benchmark.h>

#include <vector>

#include "tests/support/shipped.h"
#include "tyre/model_registry.h"

namespace {

using namespace offroad::tyre;

// The same numbers, in the same operations, as bench_python_tyre.py's grid.
std::vector<OperatingPoint> points_1e5() {
  std::vector<OperatingPoint> points;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 100; ++j)
      for (int k = 0; k < 200; ++k)
        points.push_back({-0.9 + 1.8 * j / 99.0, 0.6 * k / 199.0, 3000.0 + 1000.0 * i, 1.0});
  return points;
}

void evaluate_lines_extended_1e5(benchmark::State& state) {
  const auto model = find_model("extended")->make(offroad::test::table41_tyre(), offroad::test::shipped_soil("lean-clay-32-wes"));
  const std::vector<OperatingPoint> points = points_1e5();
  std::vector<TyreForces> forces(points.size());
  for (auto _ : state) {
    evaluate_lines(*model, points, forces);
    benchmark::DoNotOptimize(forces.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(points.size()));
}
BENCHMARK(evaluate_lines_extended_1e5)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);

}  // namespace
