// One evaluation of each closed-form and strip model at the Table 4.1 point (5.2 kN, 10 % slip,
// 10 deg slip angle, Table 4.1 soil and tyre). Targets (issue 2): empirical <= 0.2 us,
// grecenko <= 0.5 us, extended (100 strips) <= 5 us.
#include <benchmark/benchmark.h>

#include <numbers>

#include "tests/bench/table41_point.h"
#include "tests/support/shipped.h"
#include "tyre/model_registry.h"

namespace {

using namespace offroad::tyre;
using offroad::test::table41_soil;
using offroad::test::kTable41Point;
using offroad::test::table41_tyre;

void evaluate_model(benchmark::State& state, const char* name) {
  const auto model = find_model(name)->make(table41_tyre(), table41_soil());
  for (auto _ : state) {
    OperatingPoint op = kTable41Point;
    benchmark::DoNotOptimize(op);
    TyreForces f = model->evaluate(op);
    benchmark::DoNotOptimize(f);
  }
}

BENCHMARK_CAPTURE(evaluate_model, empirical, "empirical");
BENCHMARK_CAPTURE(evaluate_model, grecenko, "grecenko");
BENCHMARK_CAPTURE(evaluate_model, schwanghart, "schwanghart");
BENCHMARK_CAPTURE(evaluate_model, jurkat_brady, "jurkat-brady");
BENCHMARK_CAPTURE(evaluate_model, extended, "extended");

}  // namespace
