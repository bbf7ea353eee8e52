// The store of tyre maps (vehicle::TyreMapCache) that a run or a study owns, which makes the cases of a sweep
// cheaper: one build per distinct input, the very table a fresh build gives, safe across threads,
// and runs that do not change with it.
#include <gtest/gtest.h>

#include <cstring>
#include <numbers>
#include <thread>
#include <vector>

#include "scenarios/run/runner.h"
#include "scenarios/spec/compiled_scenario.h"
#include "tests/support/shipped.h"
#include "tyre/model_registry.h"
#include "vehicle/wheel_ground.h"

using namespace offroad;
using test::table41_soil;
using test::table41_tyre;

namespace {

const tyre::ModelInfo& model(const char* name) { return *tyre::find_model(name); }

// A coarse grid: the store's logic does not depend on the table's size.
vehicle::TyreMapGrid small_grid() {
  vehicle::TyreMapGrid g;
  g.slips = 9;
  g.slip_angles = 5;
  g.loads = 4;
  g.load_max_N = 20e3;
  return g;
}

bool same_bits(const std::optional<double>& a, const std::optional<double>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || std::memcmp(&*a, &*b, sizeof(double)) == 0;
}

}  // namespace

TEST(TyreMapCache, SameInputsShareOneMapBuiltOnce) {
  vehicle::TyreMapCache cache;
  const auto a = cache.get(model("empirical"), table41_tyre(), table41_soil(), small_grid());
  const auto b = cache.get(model("empirical"), table41_tyre(), table41_soil(), small_grid());
  EXPECT_EQ(a.get(), b.get());
  const vehicle::TyreMapCacheStats s = cache.stats();
  EXPECT_EQ(s.builds, 1);
  EXPECT_EQ(s.hits, 1);
  EXPECT_EQ(s.entries, 1u);
}

TEST(TyreMapCache, AnyDifferentInputGivesAnotherMap) {
  vehicle::TyreMapCache cache;
  // Each variant below changes one input of the shipped pair: a map is keyed on every input.
  const tyre::TyreSpec& tyre = table41_tyre();
  const tyre::Soil& soil = table41_soil();
  const auto base = cache.get(model("empirical"), tyre, soil, small_grid());
  std::vector<std::shared_ptr<const vehicle::TyreMap>> others;
  {
    tyre::Soil s = soil;
    s.cohesion_Pa += 1.0;
    others.push_back(cache.get(model("empirical"), tyre, s, small_grid()));
  }
  {
    tyre::Soil s = soil;
    s.name = "another";
    others.push_back(cache.get(model("empirical"), tyre, s, small_grid()));
  }
  {
    tyre::TyreSpec t = tyre;
    t.empirical.lateral_force_coefficient_max = 0.5;
    others.push_back(cache.get(model("empirical"), t, soil, small_grid()));
  }
  {
    tyre::TyreSpec t = tyre;
    t.models.empirical_combination = tyre::EllipseCombination::krick_linear;
    others.push_back(cache.get(model("empirical"), t, soil, small_grid()));
  }
  {
    tyre::TyreSpec t = tyre;
    t.spoke.spacing_rad *= 2.0;  // not used by this model, but part of what a map may depend on
    others.push_back(cache.get(model("empirical"), t, soil, small_grid()));
  }
  {
    vehicle::TyreMapGrid g = small_grid();
    g.load_max_N = 21e3;
    others.push_back(cache.get(model("empirical"), tyre, soil, g));
  }
  others.push_back(cache.get(model("jurkat-brady"), tyre, soil, small_grid()));
  for (std::size_t i = 0; i < others.size(); ++i) {
    EXPECT_NE(others[i].get(), base.get()) << i;
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(others[i].get(), others[j].get()) << i << " " << j;
  }
  EXPECT_EQ(cache.stats().builds, static_cast<long>(1 + others.size()));
}

TEST(TyreMapCache, ACachedMapIsTheFreshBuildToTheBit) {
  vehicle::TyreMapCache cache;
  const tyre::Soil& soil = table41_soil();
  const tyre::TyreSpec& tyre = table41_tyre();
  vehicle::TyreMapGrid grid;  // the tractor's grid for the front axle
  grid.load_max_N = 20.8e3;
  cache.get(model("extended"), tyre, soil, grid);  // built ...
  const auto cached = cache.get(model("extended"), tyre, soil, grid);  // ... and found
  const auto direct = model("extended").make(tyre, soil);
  const vehicle::TyreMap fresh(*direct, grid);
  for (double s : {-0.9, -0.05, 0.0, 0.02, 0.3, 0.95})
    for (double a_deg : {-12.0, 0.0, 2.0, 30.0})
      for (double w : {0.0, 2.0e3, 5.2e3, 25e3}) {
        const tyre::OperatingPoint op{s, a_deg * std::numbers::pi / 180.0, w, 1.0};
        const tyre::TyreForces c = cached->evaluate(op), f = fresh.evaluate(op);
        EXPECT_TRUE(same_bits(c.fx_N, f.fx_N) && same_bits(c.fy_N, f.fy_N) && same_bits(c.mz_Nm, f.mz_Nm) &&
                    same_bits(c.rolling_resistance_N, f.rolling_resistance_N) && same_bits(c.sinkage_m, f.sinkage_m))
            << s << " " << a_deg << " " << w;
      }
}

TEST(TyreMapCache, ThreadsAskingAtOnceGetOneMapBuiltOnce) {
  vehicle::TyreMapCache cache;
  vehicle::TyreMapGrid grid;  // the full grid of extended: a build of about 0.1 s, so that the threads overlap
  const tyre::TyreSpec& tyre = table41_tyre();  // loaded before the threads start
  const tyre::Soil& soil = table41_soil();
  std::vector<std::shared_ptr<const vehicle::TyreMap>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i)
    threads.emplace_back([&, i] { got[i] = cache.get(model("extended"), tyre, soil, grid); });
  for (std::thread& t : threads) t.join();
  for (const auto& m : got) EXPECT_EQ(m.get(), got[0].get());
  EXPECT_EQ(cache.stats().builds, 1);
  EXPECT_EQ(cache.stats().hits, 3);
}

TEST(TyreMapCache, KeepsTheMostRecentlyUsedAndEvictedMapsStayUsable) {
  vehicle::TyreMapCache cache;
  std::vector<std::shared_ptr<const vehicle::TyreMap>> held;
  // One more distinct soil than the store holds: the shipped loam with only its cohesion changed,
  // each a different key.
  tyre::Soil soil = table41_soil();
  for (std::size_t i = 0; i <= vehicle::kTyreMapCacheCapacity; ++i) {
    soil.cohesion_Pa = 1000.0 + static_cast<double>(i);
    held.push_back(cache.get(model("empirical"), table41_tyre(), soil, small_grid()));
  }
  EXPECT_EQ(cache.stats().entries, vehicle::kTyreMapCacheCapacity);
  // The first was evicted: asking again builds it anew; the old one still evaluates.
  soil.cohesion_Pa = 1000.0;
  const auto again = cache.get(model("empirical"), table41_tyre(), soil, small_grid());
  EXPECT_NE(again.get(), held[0].get());
  EXPECT_EQ(cache.stats().builds, static_cast<long>(vehicle::kTyreMapCacheCapacity) + 2);
  const tyre::OperatingPoint op{0.1, 0.1, 5e3, 1.0};
  EXPECT_EQ(*held[0]->evaluate(op).fy_N, *again->evaluate(op).fy_N);
}

TEST(TyreMapCache, ARunGivesTheSameResultWithTheStoreColdOrWarm) {
  const scenarios::CompiledScenario sc = scenarios::compile_scenario(std::string(OFFROAD_SOURCE_DIR) + "/scenarios/stall_in_turn.yaml",
                                                          {{"inputs.drawbar_pull", "9.5 kN"}, {"duration", "6 s"}});
  vehicle::TyreMapCache cache;
  scenarios::RunOptions options;
  options.maps = &cache;
  const scenarios::RunSummary cold = scenarios::run_scenario(sc, options);
  const long builds = cache.stats().builds;
  EXPECT_EQ(builds, 2);  // front and rear tyre on the one soil
  const scenarios::RunSummary warm = scenarios::run_scenario(sc, options);
  EXPECT_EQ(cache.stats().builds, builds);  // nothing built the second time
  EXPECT_EQ(scenarios::summary_yaml(warm), scenarios::summary_yaml(cold));
  ASSERT_EQ(warm.metrics.size(), cold.metrics.size());
  for (std::size_t i = 0; i < cold.metrics.size(); ++i)
    EXPECT_EQ(std::memcmp(&warm.metrics[i].second, &cold.metrics[i].second, sizeof(double)), 0) << cold.metrics[i].first;
}
