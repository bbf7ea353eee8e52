// A study's cases run (scenarios/run/study_run.h): shards, the results table and its reader, the
// metric names a run reports, and results that do not depend on the thread count.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "tests/scenarios/command.h"
#include "scenarios/run/runner.h"
#include "scenarios/commands/study_plots.h"
#include "scenarios/run/study_run.h"
#include "scenarios/spec/run_metrics.h"
#include "scenarios/spec/study_file.h"
#include "scenarios/spec/scenario_file.h"

using namespace offroad::scenarios;
using offroad::testing::scratch_dir;
using offroad::testing::study_file;
using offroad::testing::write_text;
namespace fs = std::filesystem;

namespace {

const std::string kScenario = std::string(OFFROAD_SOURCE_DIR) + "/scenarios/stall_in_turn.yaml";

}  // namespace

TEST(Study, ShardsCoverEveryCaseExactlyOnce) {
  EXPECT_EQ(shard_cases(10, Shard{2, 3}), (std::vector<std::size_t>{2, 5, 8}));
  EXPECT_EQ(shard_cases(10, Shard{1, 1}).size(), 10u);
  EXPECT_TRUE(shard_cases(2, Shard{3, 3}).empty());  // more shards than cases: some run nothing
  for (std::size_t cases = 0; cases <= 11; ++cases) {
    for (int n = 1; n <= 5; ++n) {
      std::multiset<std::size_t> seen;
      for (int i = 1; i <= n; ++i)
        for (std::size_t c : shard_cases(cases, Shard{i, n})) seen.insert(c);
      ASSERT_EQ(seen.size(), cases) << cases << " cases, " << n << " shards";
      for (std::size_t c = 1; c <= cases; ++c) EXPECT_EQ(seen.count(c), 1u);
    }
  }
}

TEST(Study, ShardSpecIsOneBasedIOfN) {
  const Shard s = parse_shard("2/3");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 3);
  EXPECT_EQ(parse_shard("1/1").count, 1);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/2", " 1/2", "1/2/3", "", "1/"}) {
    try {
      parse_shard(bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), std::string("offroad: error: --shard = '") + bad +
                                            "': must be I/N, whole numbers with 1 <= I <= N (shard I runs cases I, "
                                            "I+N, I+2N, ...), e.g. --shard 2/3");
    }
  }
}

TEST(Study, KnownMetricsAreExactlyWhatTheRunnerReportsForAStall) {
  // 13.5 kN on the Table 4.1 loam stalls within seconds, so every metric, the stall's too, is there.
  const CompiledScenario sc = compile_scenario(kScenario, {{"inputs.drawbar_pull", "13.5 kN"}, {"duration", "8 s"}});
  const RunSummary s = run_scenario(sc, RunOptions{});
  ASSERT_EQ(s.stop_reason, "stall");
  std::vector<std::string> names;
  for (const auto& [k, v] : s.metrics) names.push_back(k);
  // The tilt table's come after them, in a tilt table run only (tests/scenarios/run/test_tilt_table.cpp).
  names.insert(names.end(), kTiltTableMetrics.begin(), kTiltTableMetrics.end());
  EXPECT_EQ(names, known_metrics());
}

TEST(Study, AResultRowHasEmptyCellsForAbsentMetrics) {
  const Study st = load_study(study_file("row", "grid:\n  duration: [5 s]\nmetrics: [stall_steer_rad, end_time_s]\n"));
  RunSummary s;
  s.stop_reason = "end of time";
  s.metrics = {{"end_time_s", 5.0}, {"distance_m", 7.25}};
  const ResultRow row = result_row(st, 1, s);
  EXPECT_EQ(results_csv(st, {row}), "case,duration,stop_reason,stall_steer_rad,end_time_s\n1,5 s,end of time,,5\n");
  // Numbers are the shortest text that reads back as the same double.
  s.metrics = {{"end_time_s", 0.1 + 0.2}, {"stall_steer_rad", 1e-300}};
  EXPECT_EQ(results_csv(st, {result_row(st, 1, s)}),
            "case,duration,stop_reason,stall_steer_rad,end_time_s\n1,5 s,end of time,1e-300,0.30000000000000004\n");
}

TEST(Study, ResultsReadBackAsWrittenWithQuotedValues) {
  // Scenario text keys may hold commas and quotes: the CSV quotes them and reads them back.
  const std::string file =
      study_file("quote", "grid:\n  description: ['a, b', 'say \"hi\"', ' padded']\nmetrics: [end_time_s]\n");
  const Study st = load_study(file);
  std::vector<ResultRow> rows;
  for (std::size_t n = 1; n <= st.case_count(); ++n) {
    RunSummary s;
    s.stop_reason = "end of time";
    s.metrics = {{"end_time_s", static_cast<double>(n)}};
    rows.push_back(result_row(st, n, s));
  }
  const std::string csv = results_csv(st, rows);
  EXPECT_NE(csv.find("\n1,\"a, b\",end of time,1\n2,\"say \"\"hi\"\"\",end of time,2\n3,\" padded\",end"), std::string::npos)
      << csv;
  const fs::path path = fs::path(file).parent_path() / "r.csv";
  write_text(path, csv);
  const std::vector<ReadRow> back = read_results_csv(st, path.string());
  ASSERT_EQ(back.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].row.number, rows[i].number);
    EXPECT_EQ(back[i].row.values, rows[i].values);
    EXPECT_EQ(back[i].row.metrics, rows[i].metrics);
    EXPECT_EQ(back[i].line, static_cast<int>(i) + 2);
  }
  EXPECT_EQ(results_csv(st, {back[0].row, back[1].row, back[2].row}), csv);
}

TEST(Study, ResultsAreBitIdenticalOnOneAndTwoThreads) {
  // Two soils (two pairs of tyre maps) and a pull that stalls at once against one that does not:
  // two worlds stepping at the same time on two threads, sharing the cached maps.
  const Study st = load_study(study_file(
      "threads", "set:\n  duration: 4 s\ngrid:\n  terrain.soil: [sandy-loam-table-4.1, lete-sand]\n"
                 "  inputs.drawbar_pull: [0 kN, 13.5 kN]\n"));
  std::vector<std::size_t> numbers{1, 2, 3, 4};
  const std::vector<CompiledScenario> scenarios = compile_cases(st, numbers);
  auto csv_with = [&](int jobs) {
    RunCasesOptions o;
    o.jobs = jobs;
    const std::vector<RunSummary> summaries = run_cases(scenarios, numbers, o);
    return results_csv(st, result_rows(st, numbers, summaries));
  };
  const std::string one = csv_with(1);
  EXPECT_EQ(csv_with(2), one);
  EXPECT_EQ(csv_with(4), one);  // more threads than cores, and as many as cases
  EXPECT_NE(one.find("\n2,sandy-loam-table-4.1,13.5 kN,stall,"), std::string::npos) << one;
  EXPECT_NE(one.find("\n1,sandy-loam-table-4.1,0 kN,end of time,"), std::string::npos) << one;
}
