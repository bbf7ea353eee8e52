// The C interface's cost per call (issue 14: under 50 ns over the C++ call): the same model at the
// same point through TyreModel::evaluate and through offroad_evaluate, which adds the range checks
// of the point, the exception guard and the conversion of the optional results into a plain struct.
// The cheapest models show the overhead best; the difference of the two medians is the figure.
#include <benchmark/benchmark.h>

#include <numbers>

#include "bindings/c/offroad_tyre.h"
#include "tests/bench/table41_point.h"
#include "tests/support/shipped.h"
#include "tyre/model_registry.h"

namespace {

using namespace offroad::tyre;
using offroad::test::table41_soil;
using offroad::test::kTable41Point;
using offroad::test::table41_tyre;

void cpp_call(benchmark::State& state, const char* name) {
  const auto model = find_model(name)->make(table41_tyre(), table41_soil());
  WarmStart warm;
  for (auto _ : state) {
    OperatingPoint op = kTable41Point;
    benchmark::DoNotOptimize(op);
    TyreForces f = model->evaluate(op, &warm);
    benchmark::DoNotOptimize(f);
  }
}

void c_call(benchmark::State& state, const char* name) {
  offroad_tyre* tyre = nullptr;
  offroad_wheel* wheel = nullptr;
  if (offroad_tyre_create(name, "7.50x18-table-4.1", "sandy-loam-table-4.1", nullptr, 0, &tyre) != OFFROAD_OK ||
      offroad_wheel_create(tyre, &wheel) != OFFROAD_OK) {
    state.SkipWithError(offroad_last_error());
    return;
  }
  for (auto _ : state) {
    offroad_point p{kTable41Point.slip, kTable41Point.slip_angle_rad, kTable41Point.load_N, kTable41Point.speed_mps};
    benchmark::DoNotOptimize(p);
    offroad_forces f;
    benchmark::DoNotOptimize(offroad_evaluate(tyre, wheel, &p, &f));
    benchmark::DoNotOptimize(f);
  }
  offroad_wheel_free(wheel);
  offroad_tyre_free(tyre);
}

BENCHMARK_CAPTURE(cpp_call, empirical, "empirical");
BENCHMARK_CAPTURE(c_call, empirical, "empirical");
BENCHMARK_CAPTURE(cpp_call, jurkat_brady, "jurkat-brady");
BENCHMARK_CAPTURE(c_call, jurkat_brady, "jurkat-brady");
BENCHMARK_CAPTURE(cpp_call, extended, "extended");
BENCHMARK_CAPTURE(c_call, extended, "extended");

}  // namespace
