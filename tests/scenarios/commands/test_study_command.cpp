// `offroad sweep` and `offroad merge` as a user runs them: the same results on one thread, two, or
// in shards merged; the stall map's trends; and the one-line error for each kind of bad input
// (exit status 2, nothing written).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/scenarios/command.h"

using offroad::testing::read_text;
using offroad::testing::run_offroad;
using offroad::testing::scratch_dir;
using offroad::testing::write_text;
namespace fs = std::filesystem;

namespace {

const std::string kScenario = std::string(OFFROAD_SOURCE_DIR) + "/scenarios/stall_in_turn.yaml";

std::string quoted(const fs::path& p) { return offroad::testing::shell_word(p.string()); }

// A study of six short cases on two soils: no pull (no stall), a pull that stalls the tractor
// within seconds on the Table 4.1 loam but not on Lete sand, and one that stalls it on both.
const std::string kSmallStudy =
    "kind: study\n"
    "name: small\n"
    "scenario: " + kScenario + "\n"
    "set:\n"
    "  duration: 5 s\n"
    "grid:\n"
    "  terrain.soil: [sandy-loam-table-4.1, lete-sand]\n"
    "  inputs.drawbar_pull: [0 kN, 13.5 kN, 17 kN]\n"
    "metrics: [stall_steer_rad, stall_time_s, stalled, end_time_s, distance_m]\n"
    "plot: {x: inputs.drawbar_pull, y: stall_steer_rad, series: terrain.soil, y_unit: deg}\n";

// Rows of a results CSV split into cells (no quoted cells in these tests).
std::vector<std::vector<std::string>> rows_of(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

// Expects exit 2, exactly `message` on stderr (FILE stands for the study's path), nothing on
// stdout and no output folder.
void expect_error(const offroad::testing::CommandResult& r, const fs::path& study, const fs::path& out,
                  std::string message) {
  const auto at = message.find("FILE");
  if (at != std::string::npos) message.replace(at, 4, study.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, message + "\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

TEST(SweepCommand, OneAndTwoThreadsWriteTheSameResultsAndThePlot) {
  const fs::path dir = scratch_dir("sweep-jobs");
  const fs::path study = dir / "small.yaml";
  write_text(study, kSmallStudy);
  const auto one = run_offroad("sweep " + quoted(study) + " --quiet --jobs 1 --out " + quoted(dir / "one"), dir);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, "");
  const auto two = run_offroad("sweep " + quoted(study) + " --jobs 2 --out " + quoted(dir / "two"), dir);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(two.out, "small: 6 cases (end of time 3, stall 3); results in " + (dir / "two" / "results.csv").string() +
                         ", plot " + (dir / "two" / "small.png").string() + "\n");
  const std::string csv = read_text(dir / "one" / "results.csv");
  EXPECT_EQ(read_text(dir / "two" / "results.csv"), csv);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "case,terrain.soil,inputs.drawbar_pull,stop_reason,stall_steer_rad,stall_time_s,stalled,end_time_s,distance_m");
  const auto rows = rows_of(csv);
  ASSERT_EQ(rows.size(), 6u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 9u) << i;
    EXPECT_EQ(rows[i][0], std::to_string(i + 1));
  }
  // Grid order, the first key outermost; no pull: no stall and empty stall cells.
  EXPECT_EQ(rows[0][1], "sandy-loam-table-4.1");
  EXPECT_EQ(rows[0][2], "0 kN");
  EXPECT_EQ(rows[0][3], "end of time");
  EXPECT_EQ(rows[0][4], "");
  EXPECT_EQ(rows[0][6], "0");
  EXPECT_EQ(rows[4][1], "lete-sand");
  EXPECT_EQ(rows[4][2], "13.5 kN");
  const std::string png = read_text(dir / "two" / "small.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  for (const auto& e : fs::directory_iterator(dir / "two")) EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos);
}

TEST(SweepCommand, ThreeShardsMergedAreTheWholeStudy) {
  const fs::path dir = scratch_dir("sweep-shards");
  const fs::path study = dir / "small.yaml";
  write_text(study, kSmallStudy);
  const auto whole = run_offroad("sweep " + quoted(study) + " --quiet --jobs 2 --out " + quoted(dir / "whole"), dir);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const fs::path shards = dir / "shards";
  for (int i = 1; i <= 3; ++i) {
    const auto r = run_offroad("sweep " + quoted(study) + " --quiet --shard " + std::to_string(i) + "/3 --out " +
                                   quoted(shards),
                               dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_FALSE(fs::exists(shards / "results.csv"));  // a shard writes its own table only
  EXPECT_FALSE(fs::exists(shards / "small.png"));
  // Shard 2 of 3 ran cases 2 and 5.
  const auto second = rows_of(read_text(shards / "results-shard-2-of-3.csv"));
  ASSERT_EQ(second.size(), 2u);
  EXPECT_EQ(second[0][0], "2");
  EXPECT_EQ(second[1][0], "5");
  // The order of the shard files does not matter.
  const auto merged = run_offroad("merge " + quoted(study) + " " + quoted(shards / "results-shard-3-of-3.csv") + " " +
                                      quoted(shards / "results-shard-1-of-3.csv") + " " +
                                      quoted(shards / "results-shard-2-of-3.csv") + " --out " + quoted(dir / "merged"),
                                  dir);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(merged.out, "small: 6 cases from 3 files (end of time 3, stall 3); results in " +
                            (dir / "merged" / "results.csv").string() + ", plot " + (dir / "merged" / "small.png").string() +
                            "\n");
  EXPECT_EQ(read_text(dir / "merged" / "results.csv"), read_text(dir / "whole" / "results.csv"));
  EXPECT_EQ(read_text(dir / "merged" / "small.png").substr(1, 3), "PNG");
}

TEST(MergeCommand, RefusesMissingDuplicateAndForeignCases) {
  const fs::path dir = scratch_dir("merge-bad");
  const fs::path study = dir / "small.yaml";
  write_text(study, kSmallStudy);
  const fs::path shards = dir / "shards";
  for (int i = 1; i <= 2; ++i)
    ASSERT_EQ(run_offroad("sweep " + quoted(study) + " --quiet --shard " + std::to_string(i) + "/3 --out " + quoted(shards), dir)
                  .exit_code,
              0);
  const fs::path s1 = shards / "results-shard-1-of-3.csv", s2 = shards / "results-shard-2-of-3.csv";
  const fs::path out = dir / "merged";
  expect_error(run_offroad("merge " + quoted(study) + " " + quoted(s1) + " " + quoted(s2) + " --out " + quoted(out), dir), study,
               out, "offroad: error: merge: 2 of the 6 cases of study 'small' are in no shard (3, 6)");
  expect_error(run_offroad("merge " + quoted(study) + " " + quoted(s1) + " " + quoted(s1) + " --out " + quoted(out), dir), study,
               out, s1.string() + ":2: error: case = '1': also in " + s1.string() + ":2");
  // A table of another study: the same keys, other values.
  const fs::path other = dir / "other.yaml";
  std::string other_text = kSmallStudy;
  other_text.replace(other_text.find("17 kN"), 5, "16 kN");
  write_text(other, other_text);
  const fs::path s3 = shards / "results-shard-3-of-3.csv";
  ASSERT_EQ(run_offroad("sweep " + quoted(other) + " --quiet --shard 3/3 --out " + quoted(shards), dir).exit_code, 0);
  const auto r = run_offroad("merge " + quoted(study) + " " + quoted(s1) + " " + quoted(s2) + " " + quoted(s3) + " --out " +
                                 quoted(out),
                             dir);
  expect_error(r, study, out,
               s3.string() +
                   ":2: error: case = '3': inputs.drawbar_pull = '16 kN' is not case 3 of study 'small' "
                   "(inputs.drawbar_pull = '17 kN'); were the cases run from another study file?");
}

TEST(SweepCommand, TheStallMapGivesASmallerCriticalSteerForMorePull) {
  // Table 4.1 loam, with the terrain's memory (the default: the rear tyres run in the front
  // tyres' ruts): these pulls stall within 12 s of the steer ramp, the larger sooner and at a
  // smaller steer angle (the full shipped map: scenarios/studies/stall_map.yaml).
  const fs::path dir = scratch_dir("stall-map");
  const fs::path study = dir / "map.yaml";
  write_text(study,
             "kind: study\nname: map\nscenario: " + kScenario +
                 "\nset:\n  duration: 12 s\ngrid:\n  terrain.soil: [sandy-loam-table-4.1]\n"
                 "  inputs.drawbar_pull: [12.7 kN, 12.8 kN, 13 kN, 13.2 kN]\n"
                 "metrics: [stall_steer_rad, stalled]\n"
                 "plot: {x: inputs.drawbar_pull, y: stall_steer_rad, y_unit: deg}\n");
  const auto r = run_offroad("sweep " + quoted(study) + " --quiet --jobs 2 --out " + quoted(dir / "o"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = rows_of(read_text(dir / "o" / "results.csv"));
  ASSERT_EQ(rows.size(), 4u);
  double previous = 1.0;  // rad, more than the 40 deg steering stop
  for (const auto& row : rows) {
    ASSERT_EQ(row[3], "stall") << row[2];
    EXPECT_EQ(row[5], "1");
    const double steer = std::strtod(row[4].c_str(), nullptr);
    EXPECT_LT(steer, previous) << row[2];
    EXPECT_GE(steer, 0.0) << row[2];
    previous = steer;
  }
  // The first is well into the ramp, the last all but straight ahead.
  const double deg = std::acos(-1.0) / 180.0;
  EXPECT_GT(std::strtod(rows[0][4].c_str(), nullptr), 3.0 * deg);
  EXPECT_LT(std::strtod(rows[3][4].c_str(), nullptr), 1.0 * deg);
  EXPECT_EQ(read_text(dir / "o" / "map.png").substr(1, 3), "PNG");
}

TEST(SweepCommand, NoPullOnFirmGroundDoesNotStall) {
  // The whole 40 s scenario, steered to the stop, without a drawbar load.
  const fs::path dir = scratch_dir("firm");
  const fs::path study = dir / "firm.yaml";
  write_text(study, "kind: study\nname: firm\nscenario: " + kScenario +
                        "\ngrid:\n  terrain.soil: [concrete-dry, lete-sand]\n  inputs.drawbar_pull: [0 kN]\n"
                        "metrics: [stall_steer_rad, stalled, end_time_s]\n"
                        "plot: {x: terrain.soil, y: stall_steer_rad}\n");
  const auto r = run_offroad("sweep " + quoted(study) + " --jobs 2 --out " + quoted(dir / "o"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "firm: 2 cases (end of time 2); results in " + (dir / "o" / "results.csv").string() + ", plot " +
                       (dir / "o" / "firm.png").string() + "\n");
  EXPECT_EQ(read_text(dir / "o" / "results.csv"),
            "case,terrain.soil,inputs.drawbar_pull,stop_reason,stall_steer_rad,stalled,end_time_s\n"
            "1,concrete-dry,0 kN,end of time,,0,40\n"
            "2,lete-sand,0 kN,end of time,,0,40\n");
  // Soil names along x, and not one stall to draw: the plot is an empty frame that says so.
  EXPECT_EQ(read_text(dir / "o" / "firm.png").substr(1, 3), "PNG");
}

TEST(SweepCommand, BadStudiesAreOneLineErrorsAndWriteNothing) {
  const fs::path dir = scratch_dir("sweep-errors");
  const fs::path study = dir / "bad.yaml";
  const fs::path out = dir / "o";
  const std::string head = "kind: study\nname: bad\nscenario: " + kScenario + "\n";
  auto sweep = [&](const std::string& body, const std::string& options = "") {
    write_text(study, head + body);
    return run_offroad("sweep " + quoted(study) + " --out " + quoted(out) + " " + options, dir);
  };
  expect_error(sweep("grdi:\n  duration: [5 s]\n"), study, out,
               "FILE:4:1: error: grdi = '(a mapping)': unknown key (known: description, grid, kind, metrics, name, plot, "
               "scenario, set)");
  // A grid key that the scenario file does not have; the error names the study's value.
  expect_error(sweep("grid:\n  inputs.drawbar_pul: [6 kN, 7 kN]\n"), study, out,
               "FILE:5:24: error: inputs.drawbar_pul = '6 kN': unknown key (known: brake_left, brake_right, diff_lock, "
               "drawbar_pull, front_drive, front_lift, gear, lift, parking_brake, service_brake, steer, throttle, trailer_brake)");
  // Every case is checked before any runs: the bad value is the last case's.
  expect_error(sweep("grid:\n  inputs.drawbar_pull: [6 kN, 7 kN, 8 kNN]\n"), study, out,
               "FILE:5:37: error: inputs.drawbar_pull = '8 kNN': unknown unit 'kNN' (a number with an optional unit of a "
               "force (N))");
  expect_error(sweep("grid:\n  tractor.mass: [3000 kg, -1 kg]\n"), study, out,
               "FILE:5:27: error: tractor.mass = '-1 kg': must be > 0 kg");
  expect_error(sweep("grid:\n  duration: [5 s]\nplot: {x: duration, y: stall_angle}\n"), study, out,
               "FILE:6:24: error: plot.y = 'stall_angle': must be a metric of the results (end_time_s, distance_m, "
               "final_x_m, final_y_m, final_heading_rad, lateral_drift_m, peak_lateral_acceleration_mps2, "
               "peak_yaw_rate_radps, max_roll_rad, max_pitch_rad, min_wheel_load_N, max_load_transfer_ratio, cones_hit, "
               "max_path_deviation_m, rms_path_deviation_m, second_half_crab_angle_rad, second_half_steer_rad, "
               "second_half_speed_mps, second_half_yaw_rate_radps, second_half_rear_slip, stalled, max_rut_depth_m, "
               "fl_rut_depth_m, fr_rut_depth_m, rl_rut_depth_m, rr_rut_depth_m, lift_off_time_s, lift_off_roll_rad, "
               "lift_off_lateral_acceleration_mps2, lift_off_speed_mps, lift_off_load_transfer_ratio, lift_off_wheel, slide_off_time_s, "
               "critical_speed_mps, stall_time_s, "
               "stall_detected_time_s, stall_steer_rad, stall_front_left_slip_angle_rad, stall_front_right_slip_angle_rad, stall_rear_slip, "
               "lift_off_angle_rad, unloaded_wheel, overturn_angle_rad, slide_angle_rad, creep_before_lift_off_m, final_platform_angle_rad)");
  for (const char* shard : {"0/3", "4/3", "2", "1/x"}) {
    expect_error(sweep("grid:\n  duration: [5 s]\n", std::string("--shard ") + shard), study, out,
                 std::string("offroad: error: --shard = '") + shard +
                     "': must be I/N, whole numbers with 1 <= I <= N (shard I runs cases I, I+N, I+2N, ...), e.g. --shard "
                     "2/3");
  }
}

TEST(CheckCommand, ValidatesTheShippedStallMapWithEveryCase) {
  const fs::path dir = scratch_dir("check-study");
  const std::string path = std::string(OFFROAD_SOURCE_DIR) + "/scenarios/studies/stall_map.yaml";
  const auto r = run_offroad("check '" + path + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, path + ": ok (study 'stall_map', 48 cases)\n");
}
