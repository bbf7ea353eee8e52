// The per-step path allocates nothing once warm (STYLE.md, practice 10): every registered model's
// evaluate() is run with the global operator new and delete replaced by counting versions.
//
// The replacements below are global: they serve the whole test_tyre program. They forward to
// malloc / free and count only while `counting` is set, which the test does around the evaluations
// alone (never around gtest macros, which allocate).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "tests/support/shipped.h"
#include "tyre/model_registry.h"
#include "tyre/spoke.h"
#include "tyre/tyre_map.h"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

void* allocate(std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* allocate_aligned(std::size_t size, std::align_val_t alignment) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(alignment);
  const std::size_t rounded = ((size == 0 ? 1 : size) + a - 1) / a * a;  // aligned_alloc wants a multiple
  if (void* p = std::aligned_alloc(a, rounded)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t alignment) { return allocate_aligned(size, alignment); }
void* operator new[](std::size_t size, std::align_val_t alignment) { return allocate_aligned(size, alignment); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace offroad::tyre {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A vehicle-like sequence of operating points: slip, slip angle and load move a little each step
// and sweep braking to traction, so that warm starts, both patch regions and sliding are all used.
OperatingPoint step_point(int i) {
  OperatingPoint op;
  op.slip = 0.6 * std::sin(0.05 * i);
  op.slip_angle_rad = 12.0 * kDeg * std::sin(0.03 * i + 0.5);
  op.load_N = 5.2e3 + 1.5e3 * std::sin(0.02 * i);
  op.speed_mps = 2.0;
  return op;
}

// Allocations made by `evaluate` over n steps after `warm_up` steps that are not counted.
template <class Evaluate>
long allocations_in(Evaluate&& evaluate, int warm_up, int n) {
  double sink = 0.0;  // keeps the evaluations from being optimised away
  for (int i = 0; i < warm_up; ++i) sink += evaluate(i);
  allocations.store(0);
  counting.store(true);
  for (int i = warm_up; i < warm_up + n; ++i) sink += evaluate(i);
  counting.store(false);
  EXPECT_TRUE(std::isfinite(sink));
  return allocations.load();
}

// The counter itself works: a vector's growth is counted while counting, and only then.
TEST(NoAllocation, CounterSeesAnAllocationOnlyWhileCounting) {
  const long counted = allocations_in(
      [](int i) {
        std::vector<double> v(static_cast<size_t>(8 + i));
        return v[0];
      },
      3, 5);
  EXPECT_EQ(counted, 5);
}

// Every registered model, on soft soil and on a hard surface, with and without a warm start:
// no allocation in 200 evaluations after 5 warm-up evaluations.
TEST(NoAllocation, EveryRegisteredModelEvaluatesWithoutAllocating) {
  const TyreSpec& spec = offroad::test::table41_tyre();
  for (const Soil& soil : {offroad::test::table41_soil(), offroad::test::shipped_soil("concrete-dry")}) {
    for (const ModelInfo& info : registered_models()) {
      const auto model = info.make(spec, soil);
      const long cold = allocations_in([&](int i) { return model->evaluate(step_point(i)).fx_N.value_or(0.0); }, 5, 200);
      EXPECT_EQ(cold, 0) << info.name << " on " << soil.name;
      WarmStart warm;
      const long hot =
          allocations_in([&](int i) { return model->evaluate(step_point(i), &warm).fx_N.value_or(0.0); }, 5, 200);
      EXPECT_EQ(hot, 0) << info.name << " on " << soil.name << " with a warm start";
    }
  }
}

// The spoke model tabulated (the map is built outside the count), including loads beyond the map,
// where the forces are scaled with the load.
TEST(NoAllocation, TabulatedSpokeModelEvaluatesWithoutAllocating) {
  const Soil& soil = offroad::test::table41_soil();
  const SpokeModel direct(SpokeModel::params_from(offroad::test::table41_tyre(), soil), soil);
  TyreMapGrid grid;
  grid.load_max_N = 8.0e3;
  const TyreMap m(direct, grid);
  const long in_map = allocations_in([&](int i) { return *m.evaluate(step_point(i)).fx_N; }, 5, 500);
  EXPECT_EQ(in_map, 0);
  const long beyond = allocations_in(
      [&](int i) {
        OperatingPoint op = step_point(i);
        op.load_N = 9.0e3 + 10.0 * (i % 7);
        return *m.evaluate(op).fx_N;
      },
      5, 50);
  EXPECT_EQ(beyond, 0);
}

}  // namespace
}  // namespace offroad::tyre
