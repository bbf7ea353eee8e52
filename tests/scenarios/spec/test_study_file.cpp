// Study files (scenarios/spec/study_file.h): the grid's cases and their order, the settings that
// come before the grid and name their place, and the shipped stall map compiled case by case.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "tests/scenarios/command.h"
#include "scenarios/run/study_run.h"
#include "scenarios/spec/study_file.h"
#include "scenarios/spec/scenario_file.h"

using namespace offroad::scenarios;
using offroad::testing::scratch_dir;
using offroad::testing::study_file;
using offroad::testing::write_text;
namespace fs = std::filesystem;

TEST(Study, CasesAreTheGridsProductWithTheFirstKeyOutermost) {
  const Study st = load_study(study_file("product", "grid:\n  duration: [5 s, 6 s]\n  terrain.soil: [a, b, c]\n"));
  ASSERT_EQ(st.case_count(), 6u);
  EXPECT_EQ(st.case_values(1), (std::vector<std::string>{"5 s", "a"}));
  EXPECT_EQ(st.case_values(2), (std::vector<std::string>{"5 s", "b"}));
  EXPECT_EQ(st.case_values(3), (std::vector<std::string>{"5 s", "c"}));
  EXPECT_EQ(st.case_values(4), (std::vector<std::string>{"6 s", "a"}));
  EXPECT_EQ(st.case_values(6), (std::vector<std::string>{"6 s", "c"}));
  // The default metrics are all of them; the header names the parameters as written in the grid.
  EXPECT_EQ(st.metrics, known_metrics());
  EXPECT_EQ(results_header(st).substr(0, 45), "case,duration,terrain.soil,stop_reason,end_ti");
}

TEST(Study, SetValuesComeBeforeTheGridsAndNameTheirPlace) {
  const std::string file = study_file("set", "set:\n  duration: 5 s\ngrid:\n  inputs.drawbar_pull: [1 kN, 2 kN]\n");
  const Study st = load_study(file);
  const std::vector<StudySetting> s = st.case_settings(2);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].key, "duration");
  EXPECT_EQ(s[0].value, "5 s");
  EXPECT_EQ(s[0].where, file + ":5:13");
  EXPECT_EQ(s[1].key, "inputs.drawbar_pull");
  EXPECT_EQ(s[1].value, "2 kN");
}

TEST(Study, TheShippedStallMapValidates) {
  const Study st = load_study(std::string(OFFROAD_SOURCE_DIR) + "/scenarios/studies/stall_map.yaml");
  EXPECT_EQ(st.name, "stall_map");
  EXPECT_EQ(st.grid.size(), 2u);
  EXPECT_EQ(st.grid[0].values.size(), 3u);  // three soils
  EXPECT_TRUE(st.plot.enabled);
  EXPECT_EQ(compile_cases(st, shard_cases(st.case_count(), Shard{})).size(), st.case_count());
}
