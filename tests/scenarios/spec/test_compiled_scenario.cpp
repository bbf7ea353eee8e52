// The compile step (scenarios/spec/compiled_scenario.h): soils by value, each name once, zones by
// index; the terrain built from the compiled parts alone; files shared between the cases of a
// study through the cache.
#include <gtest/gtest.h>

#include <filesystem>

#include "scenarios/spec/compiled_scenario.h"
#include "tests/scenarios/command.h"

namespace fs = std::filesystem;
using namespace offroad::scenarios;
using offroad::testing::scratch_dir;
using offroad::testing::write_text;

namespace {

const std::string kHead = "kind: scenario\nname: compiled\nduration: 1 s\n";

}  // namespace

TEST(CompiledScenario, SoilsComeOnceEachTheTerrainsFirst) {
  const fs::path dir = scratch_dir("compiled-soils");
  const fs::path file = dir / "zones.yaml";
  write_text(file, kHead +
                       "terrain:\n  soil: concrete-dry\n  zones:\n"
                       "    - {name: a, soil: lete-sand, rectangle: [[10, -5], [20, 5]]}\n"
                       "    - {name: b, soil: concrete-dry, rectangle: [[20, -5], [30, 5]]}\n"
                       "    - {name: c, soil: lete-sand, rectangle: [[30, -5], [40, 5]]}\n");
  const CompiledScenario c = compile_scenario(file.string());
  ASSERT_EQ(c.soils.size(), 2u);
  EXPECT_EQ(c.soils[0].name, "concrete-dry");
  EXPECT_EQ(c.soils[1].name, "lete-sand");
  EXPECT_EQ(c.zone_soils, (std::vector<int>{1, 0, 1}));
  // The terrain made from the compiled parts puts each zone's soil where the file says.
  const offroad::sim::Terrain t = c.terrain();
  EXPECT_EQ(t.query(15.0, 0.0).soil, 1);
  EXPECT_EQ(t.query(25.0, 0.0).soil, 0);
  EXPECT_EQ(t.query(35.0, 0.0).soil, 1);
  EXPECT_EQ(t.query(0.0, 0.0).soil, 0);
}

TEST(CompiledScenario, TheTractorAndTyresComeByValueFromTheirFiles) {
  const fs::path dir = scratch_dir("compiled-tractor");
  const fs::path file = dir / "mfwd.yaml";
  write_text(file, kHead + "tractor: default-mfwd\ntractor_set:\n  mass: 3100 kg\n");
  const CompiledScenario c = compile_scenario(file.string());
  EXPECT_EQ(c.tractor.name, "default-mfwd");
  EXPECT_EQ(c.tractor.mass_kg, 3100.0);  // the scenario's tractor_set applied
  EXPECT_EQ(c.front_tyre.name, "7.50x18-table-4.1");
  EXPECT_EQ(c.rear_tyre.name, "13.6-38-estimate");
}

TEST(CompiledScenario, CasesShareTheFilesTheyNameThroughTheCache) {
  const fs::path dir = scratch_dir("compiled-cache");
  const fs::path field = dir / "ground.csv";
  write_text(field, "0,0,0\n0,0.5,0\n0,0,0\n");
  const fs::path file = dir / "hill.yaml";
  write_text(file, kHead + "terrain:\n  shape: heightfield\n  file: ground.csv\n  spacing: 10 m\n  soil: concrete-dry\n");
  CompileCache cache;
  const CompiledScenario a = compile_scenario(file.string(), {{"duration", "2 s"}}, &cache);
  const CompiledScenario b = compile_scenario(file.string(), {{"duration", "3 s"}}, &cache);
  ASSERT_TRUE(a.heightfield);
  EXPECT_EQ(a.heightfield.get(), b.heightfield.get());  // decoded once
  EXPECT_EQ(a.heightfield->columns, 3);
  EXPECT_EQ(a.heightfield->at(1, 1), 0.5);
  EXPECT_EQ(cache.soils.size(), 1u);
  EXPECT_EQ(cache.tractors.size(), 1u);
  EXPECT_EQ(cache.dry_builds.size(), 1u);  // one tractor on one terrain: built once
  EXPECT_EQ(a.scenario.duration_s, 2.0);
  EXPECT_EQ(b.scenario.duration_s, 3.0);
}
