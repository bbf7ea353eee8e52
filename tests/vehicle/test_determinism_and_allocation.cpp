// The same inputs give bit-identical time series, and the step loop allocates no heap memory once
// warm. Allocations are counted by replacing the global operator new of this test program and by
// ODE's allocation hooks (ODE allocates with its own allocator, not with operator new).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>

#include <ode/ode.h>

#include "scenarios/spec/implement_file.h"
#include "trailer_test_support.h"
#include "vehicle_test_support.h"

namespace {

// FNV-1a over the bytes of a double: bit-identical runs give the same hash.
void mix_into(std::uint64_t& h, double x) {
  unsigned char b[sizeof(double)];
  std::memcpy(b, &x, sizeof x);
  for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
}

}  // namespace

namespace {
std::atomic<long> g_news{0};
std::atomic<long> g_ode_allocs{0};

void* ode_alloc(dsizeint n) {
  ++g_ode_allocs;
  return std::malloc(n);
}
void* ode_realloc(void* p, dsizeint, dsizeint n) {
  ++g_ode_allocs;
  return std::realloc(p, n);
}
void ode_free(void* p, dsizeint) { std::free(p); }

// Installed before main, so that every ODE allocation of this program goes through the hooks.
const bool g_hooks = [] {
  dSetAllocHandler(&ode_alloc);
  dSetReallocHandler(&ode_realloc);
  dSetFreeHandler(&ode_free);
  return true;
}();
}  // namespace

void* operator new(std::size_t n) {
  ++g_news;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  ++g_news;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
// GCC 12, inlining a constructor's unwind path (the trailer rig's make_unique), takes the pointer these
// free for one of the standard operator new's and warns; every replaced new above allocates with malloc.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

using namespace offroad;
using namespace offroad::test;

namespace {

// A manoeuvre that exercises steering, throttle, brakes and gear: the controls are a pure
// function of the step number.
vehicle::TractorControls controls_at(int step, bool front_drive = false) {
  vehicle::TractorControls c;
  const double t = step * 1e-3;
  c.drive.front_drive = front_drive && t > 3.0;  // engaged part way, moving and steering
  c.drive.gear = 4;
  c.drive.throttle = t < 1.0 ? t : 1.0;
  c.steer_rad = t > 2.0 ? 0.3 * std::sin(0.8 * (t - 2.0)) : 0.0;
  c.drive.brake_left = t > 4.0 && t < 4.5 ? 0.3 : 0.0;
  return c;
}

// FNV-1a over the bytes of the state after every step.
std::uint64_t run_hash(const std::string& model, int steps) {
  Rig rig(sim::Terrain::flat({table41_soil()}), spec_with_model(model, vehicle::TyreMapMode::automatic),
          vehicle::Placement{0, 0, 0.3, 1.0});
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](double x) {
    unsigned char b[sizeof(double)];
    std::memcpy(b, &x, sizeof x);
    for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
  };
  for (int i = 0; i < steps; ++i) {
    rig.tractor->step(controls_at(i));
    const Eigen::Vector3d p = rig.tractor->position();
    const Eigen::Vector3d v = rig.tractor->velocity();
    for (int k = 0; k < 3; ++k) {
      mix(p[k]);
      mix(v[k]);
    }
    for (vehicle::Wheel w : vehicle::all_wheels) {
      mix(rig.tractor->wheel_speed_radps(w));
      const Eigen::Vector3d f = rig.tractor->wheel(w).forces().force_tyre_frame;
      for (int k = 0; k < 3; ++k) mix(f[k]);
    }
  }
  return h;
}

}  // namespace

TEST(Determinism, SameInputsGiveBitIdenticalTimeSeries) {
  for (const char* model : {"empirical", "jurkat-brady", "extended"}) {
    const std::uint64_t a = run_hash(model, 5000);
    const std::uint64_t b = run_hash(model, 5000);
    EXPECT_EQ(a, b) << model;
  }
}

TEST(Allocation, StepLoopAllocatesNothingOnceWarm) {
  for (const char* model : {"empirical", "jurkat-brady", "extended"}) {
    Rig rig(sim::Terrain::flat({table41_soil()}), spec_with_model(model, vehicle::TyreMapMode::automatic),
            vehicle::Placement{0, 0, 0.0, 1.0});
    for (int i = 0; i < 200; ++i) rig.tractor->step(controls_at(i));  // warm: ODE reserves its step memory
    const long news = g_news.load(), ode = g_ode_allocs.load();
    for (int i = 200; i < 5200; ++i) rig.tractor->step(controls_at(i));
    EXPECT_EQ(g_news.load() - news, 0) << model << ": operator new calls in 5000 steps";
    EXPECT_EQ(g_ode_allocs.load() - ode, 0) << model << ": ODE allocations in 5000 steps";
  }
  EXPECT_TRUE(g_hooks);
}

// Near rest the wheel reads its model twice (forward and mirrored, blended: docs/models.md section
// 11, "Rest and static start"): parked, and nudged to 0.03 m/s and left in neutral, with the
// default tyres (spoke, mapped) and the spoke model called directly.
TEST(Allocation, TheAtRestBlendAllocatesNothingOnceWarm) {
  for (vehicle::TyreMapMode map : {vehicle::TyreMapMode::automatic, vehicle::TyreMapMode::off}) {
    for (double nudge : {0.0, 0.03}) {
      Rig rig(sim::Terrain::flat({table41_soil()}), spec_with_model("spoke", map), vehicle::Placement{0, 0, 0.0, nudge});
      vehicle::TractorControls neutral;
      neutral.drive.parking_brake = nudge == 0.0;
      for (int i = 0; i < 200; ++i) rig.tractor->step(neutral);
      const long news = g_news.load(), ode = g_ode_allocs.load();
      for (int i = 200; i < 2200; ++i) rig.tractor->step(neutral);
      const char* what = map == vehicle::TyreMapMode::off ? "spoke direct" : "spoke mapped";
      EXPECT_EQ(g_news.load() - news, 0) << what << ", nudge " << nudge << ": operator new calls in 2000 steps";
      EXPECT_EQ(g_ode_allocs.load() - ode, 0) << what << ", nudge " << nudge << ": ODE allocations in 2000 steps";
    }
  }
}

// The front drive engaged part way (a tractor with front_drive_available): the same two properties.
TEST(Allocation, FrontDriveEngagedMidRunAllocatesNothingAndRepeatsBitForBit) {
  vehicle::TractorSpec spec = spec_with_model("extended", vehicle::TyreMapMode::automatic);
  spec.driveline.front_drive_available = true;
  auto run = [&](bool count) {
    Rig rig(sim::Terrain::flat({table41_soil()}), spec, vehicle::Placement{0, 0, 0.0, 1.0});
    for (int i = 0; i < 200; ++i) rig.tractor->step(controls_at(i, true));
    const long news = g_news.load(), ode = g_ode_allocs.load();
    std::uint64_t h = 1469598103934665603ull;
    for (int i = 200; i < 5200; ++i) {
      rig.tractor->step(controls_at(i, true));
      for (vehicle::Wheel w : vehicle::all_wheels) mix_into(h, rig.tractor->wheel_speed_radps(w));
    }
    if (count) {
      EXPECT_EQ(g_news.load() - news, 0) << "operator new calls in 5000 steps";
      EXPECT_EQ(g_ode_allocs.load() - ode, 0) << "ODE allocations in 5000 steps";
    }
    return h;
  };
  EXPECT_EQ(run(true), run(false));
}

// A mounted plough under draft control and a front weight block (two more bodies and sliders,
// the lift moving every step): the same two properties, with the default (spoke) tyres on soil.
TEST(Allocation, MountedImplementsAllocateNothingAndRepeatBitForBit) {
  vehicle::TractorSpec spec = default_tractor().tractor;
  spec.ballast.front_weights_kg = 300.0;
  const vehicle::ImplementSpec plough = scenarios::load_implement("plough-3-furrow");
  const vehicle::ImplementSpec block = scenarios::load_implement("front-weight-600kg");
  vehicle::Equipment e;
  e.rear_implement = &plough;
  e.front_implement = &block;
  e.rear_initial_lift_m = 0.2;
  auto run = [&](bool count) {
    Rig rig(sim::Terrain::flat({table41_soil()}), spec, vehicle::Placement{0, 0, 0.0, 1.0}, {}, e);
    vehicle::TractorControls c;
    c.drive.throttle = 0.8;
    c.drive.gear = 3;
    c.draft_control.enabled = true;
    c.draft_control.set_draft_N = 5000.0;
    for (int i = 0; i < 200; ++i) rig.tractor->step(c);
    const long news = g_news.load(), ode = g_ode_allocs.load();
    std::uint64_t h = 1469598103934665603ull;
    for (int i = 200; i < 5200; ++i) {
      rig.tractor->step(c);
      const vehicle::MountedImplement& p = *rig.tractor->implement(vehicle::Mount::rear);
      for (const double x : {p.lift_m(), p.draft_N(), rig.tractor->wheel_speed_radps(vehicle::Wheel::rear_left)})
        mix_into(h, x);
    }
    if (count) {
      EXPECT_EQ(g_news.load() - news, 0) << "operator new calls in 5000 steps";
      EXPECT_EQ(g_ode_allocs.load() - ode, 0) << "ODE allocations in 5000 steps";
      EXPECT_GT(rig.tractor->implement(vehicle::Mount::rear)->draft_N(), 1000.0);  // in work
    }
    return h;
  };
  EXPECT_EQ(run(true), run(false));
}

// The tractor with the shipped trailer (its tyres mapped, the default), through the manoeuvre with
// the trailer's brakes on part way: no allocation once warm, bit-identical repeats, nothing NaN.
TEST(Allocation, TractorWithTrailerAllocatesNothingAndRepeatsBitForBit) {
  const vehicle::TrailerSpec trailer = shipped_trailer().trailer;
  auto run = [&](bool count) {
    TrailerRig rig(sim::Terrain::flat({table41_soil()}), default_tractor().tractor, &trailer, vehicle::Placement{0, 0, 0.3, 1.0});
    auto brake = [](int i) { return i > 4500 && i < 5000 ? 0.7 : 0.0; };
    for (int i = 0; i < 200; ++i) rig.step(controls_at(i), brake(i));
    const long news = g_news.load(), ode = g_ode_allocs.load();
    std::uint64_t h = 1469598103934665603ull;
    bool finite = true;
    auto mix = [&](double x) {
      finite = finite && std::isfinite(x);
      mix_into(h, x);
    };
    for (int i = 200; i < 5200; ++i) {
      EXPECT_TRUE(rig.step(controls_at(i), brake(i))) << i;
      for (int k = 0; k < 3; ++k) {
        mix(rig.tractor->position()[k]);
        mix(rig.trailer->position()[k]);
        mix(rig.trailer->hitch_force_world()[k]);
      }
      for (vehicle::TrailerWheel w : vehicle::all_trailer_wheels) {
        mix(rig.trailer->wheel_speed_radps(w));
        mix(rig.trailer->wheel(w).forces().force_tyre_frame.x());
      }
    }
    if (count) {
      EXPECT_EQ(g_news.load() - news, 0) << "operator new calls in 5000 steps";
      EXPECT_EQ(g_ode_allocs.load() - ode, 0) << "ODE allocations in 5000 steps";
    }
    EXPECT_TRUE(finite);
    return h;
  };
  EXPECT_EQ(run(true), run(false));
}
