// A scenario with a trailer (scenarios/trailer_turn.yaml): it runs, twice to the same bytes, with
// the trailer's columns after the tractor's and finite values; a run without a trailer keeps the
// tractor's columns exactly; and the trailer's keys refuse what they must, with one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/run/outputs.h"
#include "tests/scenarios/command.h"

namespace fs = std::filesystem;
using namespace offroad;
using offroad::testing::read_text;
using offroad::testing::run_offroad;
using offroad::testing::scratch_dir;
using offroad::testing::shell_word;
using offroad::testing::write_text;

namespace {
const std::string kTrailerTurn = std::string(OFFROAD_SOURCE_DIR) + "/scenarios/trailer_turn.yaml";
}  // namespace

TEST(TrailerRun, TheShippedTrailerTurnRunsTwiceToTheSameBytes) {
  const fs::path dir = scratch_dir("trailer-run");
  std::string series[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path out = dir / ("out" + std::to_string(k));
    const auto r = run_offroad("run " + shell_word(kTrailerTurn) + " --out " + shell_word(out.string()) + " --quiet --no-plots", dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    series[k] = read_text(out / "timeseries.csv");
  }
  EXPECT_EQ(series[0], series[1]);
  std::istringstream in(series[0]);
  std::string header, line;
  std::getline(in, header);
  // The tractor's columns as a run without the trailer writes them, then the trailer's.
  const fs::path alone_file = dir / "alone.yaml";
  std::string alone = read_text(kTrailerTurn);
  alone.replace(alone.find("trailer: farm-trailer-5t\n"), std::string("trailer: farm-trailer-5t\n").size(), "");
  alone.replace(alone.find("inputs:"), alone.find("course:") - alone.find("inputs:"), "");
  write_text(alone_file, alone + "\n");
  const auto r = run_offroad("run " + shell_word(alone_file.string()) + " --set duration=0.1s --out " + shell_word((dir / "alone").string()) +
                                 " --quiet --no-plots",
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream alone_series(read_text(dir / "alone" / "timeseries.csv"));
  std::string alone_header;
  std::getline(alone_series, alone_header);
  EXPECT_EQ(alone_header.find("hitch"), std::string::npos);
  EXPECT_EQ(header, alone_header + scenarios::trailer_columns());
  std::vector<std::string> names;
  {
    std::stringstream cells(header);
    std::string name;
    while (std::getline(cells, name, ',')) names.push_back(name);
  }
  auto column = [&](const std::string& name) {
    const auto at = std::find(names.begin(), names.end(), name);
    EXPECT_NE(at, names.end()) << name;
    return static_cast<std::size_t>(at - names.begin());
  };
  const std::size_t speed = column("forward_speed_mps"), pull = column("hitch_pull_N"), brake = column("tl_brake_torque_Nm");
  int rows = 0;
  double pull_before = 0.0, pull_braking = 0.0, speed_before = 0.0, speed_after = 0.0, brake_torque = 0.0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), names.size());
    for (double x : v) ASSERT_TRUE(std::isfinite(x)) << line;
    // At 30 s the tractor goes to neutral and the trailer brakes at 0.6.
    if (v[0] > 29.0 && v[0] < 30.0) {
      pull_before = v[pull];
      speed_before = v[speed];
    }
    if (v[0] > 30.05 && v[0] < 30.3) {
      pull_braking = std::max(pull_braking, v[pull]);
      brake_torque = v[brake];
    }
    if (v[0] > 32.0) speed_after = std::max(speed_after, std::abs(v[speed]));  // the largest once stopped
    ++rows;
  }
  EXPECT_EQ(rows, 3600);
  // The tractor pulls the rolling trailer (rolling resistance on the loam), then, coasting, drags the
  // braked one harder until the combination stops and is held there.
  EXPECT_GT(pull_before, 1000.0);
  EXPECT_GT(speed_before, 1.5);
  EXPECT_GT(pull_braking, pull_before + 1000.0);
  EXPECT_LT(brake_torque, -1000.0);  // against the wheel's forward spin
  EXPECT_LT(speed_after, 0.05);
}

TEST(TrailerRun, TrailerKeysWithoutATrailerAndABadTrailerAreOneLine) {
  const fs::path dir = scratch_dir("trailer-bad");
  const fs::path file = dir / "s.yaml";
  auto expect_bad = [&](const std::string& text, const std::string& args, const std::string& message) {
    write_text(file, text);
    const fs::path out = dir / "out";
    const auto r = run_offroad("run " + shell_word(file.string()) + args + " --out " + shell_word(out.string()) + " --quiet --no-plots", dir);
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_EQ(r.err, message + "\n") << text;
    EXPECT_FALSE(fs::exists(out));
  };
  const std::string base = "kind: scenario\nname: t\nduration: 1 s\n";
  expect_bad(base + "trailer_set:\n  payload.mass: 1 t\n", "",
             file.string() + ":5:3: error: trailer_set = '(a mapping)': needs a trailer: the scenario names none");
  expect_bad(base + "inputs:\n  trailer_brake: 0.5\n", "",
             file.string() + ":5:18: error: inputs.trailer_brake = '(a brake input)': needs a trailer: the scenario names none");
  expect_bad(base, " --set trailer.payload.mass=1t",
             "offroad: error: --set trailer.payload.mass = '1t': needs a trailer: the scenario names none");
  // The payload's centre moved behind the axle, so far that the loaded centre of mass is too: at the
  // key that set it, in the scenario.
  expect_bad(base + "trailer: farm-trailer-5t\ntrailer_set:\n  payload.cg_ahead_of_axle: -1.5 m\n", "",
             file.string() +
                 ":6:29: error: trailer_set.payload.cg_ahead_of_axle = '-1.5 m': must put the loaded trailer's centre of mass ahead of "
                 "the axle and behind the hitch eye");
}

// A trailer file is read as strictly as the other kinds: a value outside its rule and an unknown
// key, each one line at its place, exit status 2.
TEST(TrailerRun, ABadTrailerFileIsOneLineAtItsPlace) {
  const fs::path dir = scratch_dir("trailer-file");
  const fs::path file = dir / "t.yaml";
  auto expect_bad = [&](const std::string& text, const std::string& message) {
    write_text(file, text);
    const auto r = run_offroad("check " + shell_word(file.string()), dir);
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_EQ(r.err, file.string() + message + "\n") << text;
    EXPECT_EQ(r.out, "");
  };
  expect_bad("kind: trailer\nname: t\nbase: farm-trailer-5t\naxle:\n  track: -1 m\n", ":5:10: error: axle.track = '-1 m': must be > 0 m");
  expect_bad("kind: trailer\nname: t\nwheels: 2\n",
             ":3:1: error: wheels = '2': unknown key (known: axle, brakes, description, drawbar, empty, kind, name, payload, source)");
}
