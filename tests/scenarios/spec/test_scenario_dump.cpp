// `offroad check --dump` (scenarios/spec/scenario_dump.h): the dump of a scenario, written to another
// folder, runs exactly as the scenario does (the same time series, byte for byte), and the dump of
// the dump is the dump: every default and every name was resolved the first time.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "scenarios/run/runner.h"
#include "scenarios/spec/compiled_scenario.h"
#include "scenarios/spec/scenario_dump.h"
#include "tests/scenarios/command.h"

namespace fs = std::filesystem;
using namespace offroad::scenarios;
using offroad::testing::read_text;
using offroad::testing::run_offroad;
using offroad::testing::scratch_dir;
using offroad::testing::shipped_scenario;
using offroad::testing::write_text;

namespace {

// The time series of a run of `path` with `overrides`, into `out`; the tyre maps are built once for
// the test's runs (a map is a function of the tyre, model and soil only).
std::string time_series(const std::string& path, const std::vector<Override>& overrides, const fs::path& out) {
  static offroad::vehicle::TyreMapCache maps;
  RunOptions o;
  o.out_dir = out.string();
  o.maps = &maps;
  run_scenario(compile_scenario(path, overrides), o);
  return read_text(out / "timeseries.csv");
}

std::string without_comments(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) out += line + "\n";
  return out;
}

}  // namespace

class ShippedScenarioDump : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScenarioDump, RunsTheSameFromItsDumpInAnotherFolder) {
  const std::vector<Override> short_run = {{"duration", "1 s"}};
  const std::string name = GetParam();
  const fs::path dir = scratch_dir("dump-" + name);
  const std::string dump = dump_scenario(shipped_scenario(name), short_run);
  write_text(dir / "dumped.yaml", dump);  // not beside the scenario: relative names would not resolve
  EXPECT_EQ(time_series((dir / "dumped.yaml").string(), {}, dir / "from-dump"),
            time_series(shipped_scenario(name), short_run, dir / "from-file"));
  EXPECT_EQ(without_comments(dump_scenario((dir / "dumped.yaml").string())), without_comments(dump));
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedScenarioDump,
                         ::testing::Values("lane_change", "lane_change_soil", "sideslope", "stall_in_turn",
                                           "steady_circle", "step_steer", "brake_in_turn", "road_to_field",
                                           "multi_pass", "rut_following", "ploughing", "slope_turn"));

TEST(ScenarioDump, OverridesAndTheTractorsOwnAreWrittenIntoTheDump) {
  const std::vector<Override> overrides = {
      {"duration", "1 s"}, {"terrain.slope", "12 deg"}, {"tractor.mass", "3500 kg"}, {"tractor.front.track", "1.6 m"}};
  const fs::path dir = scratch_dir("dump-overrides");
  const std::string dump = dump_scenario(shipped_scenario("sideslope"), overrides);
  EXPECT_NE(dump.find("slope: 12 deg\n"), std::string::npos) << dump;
  EXPECT_NE(dump.find("tractor_set:\n  mass: 3500 kg\n  front.track: 1.6 m\n"), std::string::npos) << dump;
  // A key left out is written with the value it took: the time step's default, 1 ms.
  EXPECT_NE(dump.find("\ntime_step: 0.001\n"), std::string::npos) << dump;
  // A section whose presence turns a rule on is not written when it was not given.
  EXPECT_EQ(dump.find("stall"), std::string::npos) << dump;
  write_text(dir / "dumped.yaml", dump);
  EXPECT_EQ(time_series((dir / "dumped.yaml").string(), {}, dir / "a"),
            time_series(shipped_scenario("sideslope"), overrides, dir / "b"));
}

TEST(ScenarioDump, CheckDumpPrintsItAndRefusesAFileThatIsNoScenario) {
  const fs::path dir = scratch_dir("dump-cli");
  const auto r = run_offroad("check --dump '" + shipped_scenario("step_steer") + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, dump_scenario(shipped_scenario("step_steer")));
  const std::string soil = (fs::path(OFFROAD_SOURCE_DIR) / "scenarios/soils/lete-sand.yaml").string();
  const auto bad = run_offroad("check --dump '" + soil + "'", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "offroad: error: --dump = 'soil': takes a scenario file\n");
  EXPECT_EQ(bad.out, "");
}

TEST(ScenarioDump, ATyreNamedRelativelyInTractorSetIsWrittenByItsPath) {
  const fs::path dir = scratch_dir("dump-reltyre");
  write_text(dir / "my-tyre.yaml", "kind: tyre\nbase: 7.50x18-table-4.1\nname: my-tyre\n");
  write_text(dir / "my-tractor.yaml", "kind: tractor\nbase: default-2wd\nname: mine\n");
  write_text(dir / "s.yaml", "kind: scenario\nname: rel\ntractor: " + (dir / "my-tractor.yaml").string() +
                                 "\ntractor_set: {front.tyre: ./my-tyre.yaml}\nduration: 0.3 s\ninitial: {speed: 1 m/s}\n");
  const std::string dump = dump_scenario((dir / "s.yaml").string());
  EXPECT_NE(dump.find("front.tyre: " + fs::weakly_canonical(dir / "my-tyre.yaml").string()), std::string::npos) << dump;
  fs::create_directories(dir / "elsewhere");
  write_text(dir / "elsewhere" / "d.yaml", dump);
  EXPECT_EQ(time_series((dir / "elsewhere" / "d.yaml").string(), {}, dir / "a"), time_series((dir / "s.yaml").string(), {}, dir / "b"));
  EXPECT_EQ(without_comments(dump_scenario((dir / "elsewhere" / "d.yaml").string())), without_comments(dump));
}
