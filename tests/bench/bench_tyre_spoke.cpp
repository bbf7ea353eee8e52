// Cost of one SpokeModel evaluation at the Table 4.1 conditions (10 % slip, 10 deg, 5.2 kN):
// cold (no warm start), warm-started from the previous step's solution, and tabulated.
#include <benchmark/benchmark.h>

#include "tests/support/shipped.h"
#include "tyre/spoke.h"
#include "tyre/tyre_map.h"

namespace {

using namespace offroad::tyre;
using offroad::test::table41_soil;
using offroad::test::table41_tyre;

OperatingPoint table_4_1_point() {
  OperatingPoint op;
  op.slip = 0.1;
  op.slip_angle_rad = 10.0 * M_PI / 180.0;
  op.load_N = 5.2e3;
  return op;
}

void BM_SpokeCold(benchmark::State& state) {
  const SpokeModel m(SpokeModel::params_from(table41_tyre(), table41_soil()), table41_soil());
  const OperatingPoint op = table_4_1_point();
  for (auto _ : state) benchmark::DoNotOptimize(m.evaluate(op));
}
BENCHMARK(BM_SpokeCold);

// A vehicle step: the operating point moves a little (slip by 1e-3, slip angle by 0.01 deg, load
// by 5 N) and the previous solution seeds the next.
void BM_SpokeWarm(benchmark::State& state) {
  const SpokeModel m(SpokeModel::params_from(table41_tyre(), table41_soil()), table41_soil());
  OperatingPoint op = table_4_1_point();
  WarmStart warm;
  m.evaluate(op, &warm);
  int i = 0;
  for (auto _ : state) {
    const double sign = (i++ % 2) ? 1.0 : -1.0;
    op.slip = 0.1 + sign * 1e-3;
    op.slip_angle_rad = (10.0 + sign * 0.01) * M_PI / 180.0;
    op.load_N = 5.2e3 + sign * 5.0;
    benchmark::DoNotOptimize(m.evaluate(op, &warm));
  }
}
BENCHMARK(BM_SpokeWarm);

void BM_SpokeTabulated(benchmark::State& state) {
  const SpokeModel direct(SpokeModel::params_from(table41_tyre(), table41_soil()), table41_soil());
  TyreMapGrid grid;
  grid.load_max_N = 20.8e3;  // as the vehicle maps the front tyre: 4 x its static load
  const TyreMap m(direct, grid);
  OperatingPoint op = table_4_1_point();
  int i = 0;
  for (auto _ : state) {
    op.slip = 0.1 + ((i++ % 2) ? 1e-3 : -1e-3);
    benchmark::DoNotOptimize(m.evaluate(op));
  }
}
BENCHMARK(BM_SpokeTabulated);

}  // namespace
