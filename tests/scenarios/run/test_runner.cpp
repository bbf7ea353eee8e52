// The shipped scenarios as a user runs them, and the claims issue 5 makes of them.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/scenarios/command.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/run/runner.h"
#include "scenarios/spec/scenario_file.h"
#include "tyre/model_registry.h"

namespace fs = std::filesystem;
using namespace offroad::scenarios;
using offroad::testing::read_text;
using offroad::testing::run_offroad;
using offroad::testing::scratch_dir;
using offroad::testing::write_text;

namespace {

std::string shipped(const std::string& name) { return offroad::testing::shipped_scenario(name); }

RunSummary run(const std::string& name, const std::vector<Override>& overrides = {}) {
  return run_scenario(compile_scenario(shipped(name), overrides), RunOptions{});
}

}  // namespace

TEST(ShippedScenarios, EachRunsToCompletionAndPassesCheck) {
  for (const char* name : {"lane_change", "lane_change_soil", "sideslope", "stall_in_turn", "steady_circle",
                           "step_steer", "brake_in_turn", "road_to_field", "multi_pass", "rut_following", "ploughing"}) {
    EXPECT_EQ(check_file(shipped(name)), std::string("scenario '") + name + "'");
    const RunSummary s = run(name);
    EXPECT_FALSE(s.interrupted) << name;
    EXPECT_TRUE(s.stop_reason == "end of time" || s.stop_reason == "stall") << name << ": " << s.stop_reason;
    for (const SummaryEvent& e : s.events) EXPECT_NE(e.kind, "numerical trouble") << name << " at " << e.time_s;
    EXPECT_GT(s.metric("distance_m"), 1.0) << name;
    // Only the stall in a turn gets stuck (and stalls, which stops it: no warning); no other shipped
    // run lifts a wheel, gets stuck, slides downhill or puts its steering on the stop.
    std::set<std::string> kinds;
    for (const SummaryEvent& e : s.events) kinds.insert(e.kind);
    const std::set<std::string> expected =
        std::string(name) == "stall_in_turn" ? std::set<std::string>{"stall", "stuck"} : std::set<std::string>{};
    EXPECT_EQ(kinds, expected) << name;
    EXPECT_TRUE(s.warnings.empty()) << name << ": " << (s.warnings.empty() ? "" : s.warnings[0]);
  }
}

TEST(ShippedScenarios, LaneChangeOnConcreteStaysInsideTheCones) {
  const RunSummary concrete = run("lane_change");
  EXPECT_EQ(concrete.metric("cones_hit"), 0.0);
  EXPECT_EQ(concrete.stop_reason, "end of time");
  // The course was driven: the tractor ends beyond the last section (x0 + 110 m), back on its line.
  EXPECT_GT(concrete.metric("final_x_m"), 120.0);
}

namespace {

// The largest |front slip angle| of a run and the |front Fy| at that sample, from its time series.
struct FrontPeak {
  double slip_angle_rad = 0.0, fy_N = 0.0, fz_N = 0.0;
};
// A run's timeseries.csv: the column names and the rows as numbers.
struct TimeSeries {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    const auto at = std::find(names.begin(), names.end(), name);
    EXPECT_NE(at, names.end()) << name;
    return static_cast<std::size_t>(at - names.begin());
  }
};
TimeSeries read_time_series(const fs::path& csv_path) {
  std::istringstream csv(read_text(csv_path));
  auto cells = [](const std::string& line) {
    std::vector<std::string> v;
    std::istringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(cell);
    return v;
  };
  TimeSeries t;
  std::string line;
  std::getline(csv, line);
  t.names = cells(line);
  while (std::getline(csv, line)) {
    std::vector<double> row;
    for (const std::string& cell : cells(line)) row.push_back(std::strtod(cell.c_str(), nullptr));
    EXPECT_EQ(row.size(), t.names.size());
    t.rows.push_back(std::move(row));
  }
  return t;
}

FrontPeak front_peak_of_run(const std::string& name) {
  const fs::path dir = scratch_dir("front-peak-" + name);
  RunOptions options;
  options.out_dir = dir.string();
  run_scenario(compile_scenario(shipped(name)), options);
  const TimeSeries t = read_time_series(dir / "timeseries.csv");
  const std::size_t alpha = t.column("fl_slip_angle_rad"), fy = t.column("fl_Fy_N"), fz = t.column("fl_Fz_N");
  FrontPeak peak;
  for (const std::vector<double>& v : t.rows)
    if (std::abs(v[alpha]) > peak.slip_angle_rad) peak = {std::abs(v[alpha]), std::abs(v[fy]), v[fz]};
  return peak;
}

}  // namespace

// Issue 5 expected the soil lane change to deviate more from its path than the concrete one. With
// the calibrated tyres it does not (0.093 m against 0.144 m at 20 km/h): the Stanley driver's
// 3 m preview steers in ahead of each curve, its steady cross-track error is about
// v (alpha_f - preview x curvature) / gain, and the soil's larger front slip angle offsets the
// preview (docs/scenarios.md). What the soil does change is the slip angle the same course needs:
// alpha = Fy / C_alpha at the front wheel, with C_alpha from the tyre model alone (the default
// spoke tyre evaluated directly on each soil at the wheel's load), so the ratio of the peak front
// slip angles is the ratio of the cornering compliances times that of the forces (15 %: the
// transient lag of the relaxation length, and Fy is not quite linear at 2-3 deg).
TEST(ShippedScenarios, LaneChangeOnSoilNeedsTheSlipAngleItsCorneringStiffnessGives) {
  const FrontPeak concrete = front_peak_of_run("lane_change"), soil = front_peak_of_run("lane_change_soil");
  const offroad::tyre::TyreSpec tyre = load_tyre("7.50x18-table-4.1");
  const offroad::tyre::ModelInfo* spoke = offroad::tyre::find_model("spoke");
  ASSERT_NE(spoke, nullptr);
  auto c_alpha = [&](const std::string& soil_name, double load) {
    const auto m = spoke->make(tyre, load_soil(soil_name));
    const double a = 0.5 * std::acos(-1.0) / 180.0;
    return (*m->evaluate({0.0, a, load, 1.0}).fy_N - *m->evaluate({0.0, -a, load, 1.0}).fy_N) / (2.0 * a);
  };
  const double expected = (soil.fy_N / c_alpha("sandy-loam-table-4.1", soil.fz_N)) /
                          (concrete.fy_N / c_alpha("concrete-dry", concrete.fz_N));
  EXPECT_NEAR(soil.slip_angle_rad / concrete.slip_angle_rad, expected, 0.15 * expected);
  EXPECT_GT(soil.slip_angle_rad, 1.3 * concrete.slip_angle_rad);  // C_alpha: 14 kN/rad on concrete, 10 on the loam
  // Without the preview's anticipation the cross-track error is about v alpha_f / gain, and the
  // soil, with its larger slip angles, deviates more (issue 5's expectation).
  const std::vector<Override> short_preview = {{"drivers.path.preview", "0.1 m"}};
  EXPECT_GT(run("lane_change_soil", short_preview).metric("max_path_deviation_m"),
            run("lane_change", short_preview).metric("max_path_deviation_m"));
}

TEST(ShippedScenarios, SideslopeCrabAndDriftGrowWithTheSlope) {
  double last_crab = 0.0, last_drift = 0.0;
  for (const char* slope : {"5 deg", "10 deg", "15 deg"}) {
    const RunSummary s = run("sideslope", {{"terrain.slope", slope}});
    const double crab = std::abs(s.metric("second_half_crab_angle_rad"));
    const double drift = std::abs(s.metric("lateral_drift_m"));
    EXPECT_GT(crab, last_crab) << slope;
    EXPECT_GT(drift, last_drift) << slope;
    // The tractor yaws uphill to hold the line: crab towards the slope, steer into it.
    EXPECT_LT(s.metric("second_half_crab_angle_rad"), 0.0) << slope;
    last_crab = crab;
    last_drift = drift;
  }
}

TEST(ShippedScenarios, StallInTurnMorePullStallsAtASmallerSteerAngle) {
  const RunSummary light = run("stall_in_turn", {{"inputs.drawbar_pull", "12.3 kN"}});
  const RunSummary heavy = run("stall_in_turn", {{"inputs.drawbar_pull", "12.6 kN"}});
  ASSERT_EQ(light.stop_reason, "stall");
  ASSERT_EQ(heavy.stop_reason, "stall");
  EXPECT_LT(heavy.metric("stall_steer_rad"), light.metric("stall_steer_rad"));
  // Without a drawbar load on firm ground it does not stall at all.
  const RunSummary firm = run("stall_in_turn", {{"inputs.drawbar_pull", "0 kN"}, {"terrain.soil", "concrete-dry"}});
  EXPECT_EQ(firm.stop_reason, "end of time");
  EXPECT_EQ(firm.metric("stalled"), 0.0);
}

TEST(RunCommand, WritesTimeSeriesSummaryAndPlots) {
  const fs::path dir = scratch_dir("run");
  const auto r = run_offroad("run '" + shipped("step_steer") + "' --out '" + dir.string() + "/o' --set duration=2s --quiet", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read_text(dir / "o" / "timeseries.csv");
  EXPECT_EQ(csv.rfind("time_s,x_m,y_m,z_m,heading_rad,forward_speed_mps,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 200);  // 2 s at 100 rows a second, plus the header
  const std::string summary = read_text(dir / "o" / "summary.yaml");
  EXPECT_NE(summary.find("stop_reason: end of time"), std::string::npos);
  EXPECT_NE(summary.find("interrupted: false"), std::string::npos);
  for (const char* p : {"trajectory.png", "time_histories.png", "wheel_slip.png", "wheel_forces.png"})
    EXPECT_TRUE(fs::exists(dir / "o" / "plots" / p)) << p;
}

TEST(RunCommand, BadScenarioInputIsOneLineAndWritesNothing) {
  const fs::path dir = scratch_dir("run-errors");
  const std::string base = read_text(shipped("step_steer"));
  struct Case { std::string change_from, change_to, message; };
  const Case cases[] = {
      {"duration: 8 s", "duration: 8 s\ncolour: red", "FILE:11:1: error: colour = 'red': unknown key (known: course, description, draft_control, drawbar, drivers, duration, front_implement, implement, initial, inputs, kind, name, output_rate, stop, terrain, time_step, tractor, tractor_set, trailer, trailer_set, video)"},
      {"duration: 8 s", "duration: -8 s", "FILE:10:11: error: duration = '-8 s': must be in (0 s, 3600 s]"},
      {"duration: 8 s", "duration: 8 m", "FILE:10:11: error: duration = '8 m': unit is a length (m), expected a time (s) (a number with an optional unit of a time (s))"},
      {"  soil: concrete-dry", "  soil: marsh", "FILE:7:9: error: terrain.soil = 'marsh': unknown soil (known: asphalt-dry, asphalt-wet, clayey-soil-38-thailand, clayey-soil-55-thailand, concrete-dry, concrete-wet, dry-sand-lll, grenville-loam-24, heavy-clay-25-wes, heavy-clay-40-wes, lean-clay-22-wes, lean-clay-32-wes, lete-sand, north-gower-clayey-loam-46, rubicon-sandy-loam-43, sandy-loam-11-michigan, sandy-loam-15-lll, sandy-loam-22-lll, sandy-loam-23-michigan, sandy-loam-26-hanamoto, sandy-loam-32-hanamoto, sandy-loam-table-4.1, snow-sweden, snow-us, snow-us-harrison, tilt-platform, upland-sandy-loam-51; or a path to a .yaml file)"},
      {"keys: [[0 s, 0 deg], [2 s, 8 deg]]", "keys: [[2 s, 0 deg], [1 s, 8 deg]]", "FILE:17:11: error: inputs.steer.keys = '1 s': keyframe times must increase strictly"},
      {"    target: 20 km/h", "    target: fast", "FILE:13:13: error: drivers.speed.target = 'fast': not a number (a number with an optional unit of a speed (m/s))"},
  };
  for (const Case& c : cases) {
    std::string body = base;
    ASSERT_NE(body.find(c.change_from), std::string::npos) << c.change_from;
    body.replace(body.find(c.change_from), c.change_from.size(), c.change_to);
    const fs::path file = dir / "bad.yaml";
    write_text(file, body);
    const auto r = run_offroad("run '" + file.string() + "' --out '" + (dir / "o").string() + "' --quiet", dir);
    std::string expected = c.message;
    if (expected.find("FILE") != std::string::npos) expected.replace(expected.find("FILE"), 4, file.string());
    EXPECT_EQ(r.exit_code, 2) << c.change_to;
    EXPECT_EQ(r.err, expected + "\n") << c.change_to;
    EXPECT_FALSE(fs::exists(dir / "o")) << c.change_to;
  }
  const auto bad_set = run_offroad("run '" + shipped("step_steer") + "' --set duration --quiet", dir);
  EXPECT_EQ(bad_set.exit_code, 2);
  EXPECT_EQ(bad_set.err, "offroad: error: --set = 'duration': must be KEY=VALUE, e.g. duration=5s or tractor.mass=3500kg\n");
  const auto bad_size = run_offroad("run '" + shipped("step_steer") + "' --video '" + (dir / "v.mp4").string() + "' --size 1280x7 --quiet", dir);
  EXPECT_EQ(bad_size.exit_code, 2);
  EXPECT_EQ(bad_size.err, "offroad: error: --size = '1280x7': must be WIDTHxHEIGHT, even, from 16x16 to 7680x4320\n");
  EXPECT_FALSE(fs::exists(dir / "v.mp4"));
}

// inputs.front_drive: refused at loading, with its place, on a tractor without front drive (run and
// check alike); on default-mfwd it engages, and with nothing to pull the 3 % lead makes the front
// tyres push and the rear ones brake.
TEST(RunCommand, FrontDriveNeedsATractorThatHasOne) {
  const fs::path dir = scratch_dir("front-drive");
  const std::string base = read_text(shipped("step_steer"));
  ASSERT_EQ(base.back(), '\n');
  const std::string rule =
      "the tractor 'default-2wd' has no front drive (driveline.front_drive_available: false); choose one that has, "
      "e.g. tractor: default-mfwd";
  struct Case { std::string line, message; };
  const Case cases[] = {
      {"  front_drive: true\n", "FILE:18:16: error: inputs.front_drive = 'true': " + rule},
      {"  front_drive: {interpolation: step, keys: [[0 s, 0], [3 s, 1]]}\n",
       "FILE:18:16: error: inputs.front_drive = '(a timeline, on at 3 s)': " + rule},
  };
  const fs::path file = dir / "front.yaml";
  for (const Case& c : cases) {
    write_text(file, base + c.line);
    const std::string expected = file.string() + c.message.substr(4) + "\n";
    const auto run = run_offroad("run '" + file.string() + "' --out '" + (dir / "o").string() + "' --quiet", dir);
    EXPECT_EQ(run.exit_code, 2) << c.line;
    EXPECT_EQ(run.err, expected) << c.line;
    EXPECT_FALSE(fs::exists(dir / "o"));
    const auto check = run_offroad("check '" + file.string() + "'", dir);
    EXPECT_EQ(check.exit_code, 2) << c.line;
    EXPECT_EQ(check.err, expected) << c.line;
  }
  // Off, or never above 0.5, it asks nothing of the tractor.
  write_text(file, base + "  front_drive: false\n");
  EXPECT_NO_THROW(load_scenario(file.string()));

  // Engaged on default-mfwd, straight at 20 km/h before the steer step: the last row.
  write_text(file, base + "  front_drive: true\n");
  const fs::path out = dir / "o-mfwd";
  const auto r = run_offroad("run '" + file.string() + "' --out '" + out.string() +
                                 "' --set tractor=default-mfwd --set duration=1.9s --no-plots --quiet",
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const TimeSeries t = read_time_series(out / "timeseries.csv");
  ASSERT_FALSE(t.rows.empty());
  auto value = [&](const std::string& name) { return t.rows.back()[t.column(name)]; };
  // Nothing pulls, and the rims are tied at the lead: the front tyres push and brake the rear ones
  // (power circulates through the ground and back through the transfer).
  EXPECT_GT(value("fl_Fx_N"), 0.0);
  EXPECT_LT(value("rl_Fx_N"), 0.0);
  // Their slips are those of rims 3 % apart over the same ground speed: omega R / U is 1/(1 - s)
  // driving (eq. 4.8) and 1 + s braking (eq. 4.9). 1e-3: the slips are the tyres' deflection
  // states, 1.9 s after the start from free rolling, not yet exactly steady.
  const double s_front = value("fl_slip"), s_rear = value("rl_slip");
  auto ratio = [](double s) { return s >= 0.0 ? 1.0 / (1.0 - s) : 1.0 + s; };
  EXPECT_NEAR(ratio(s_front), 1.03 * ratio(s_rear), 1e-3);
}

TEST(RunCommand, AnInterruptedRunLeavesAValidCsvAndASummarySayingSo) {
  const fs::path dir = scratch_dir("interrupt");
  // SIGINT two seconds into an hour-long run (a few hundred times real time, so still running);
  // the outputs must be complete files up to the cut.
  const std::string cmd = std::string(OFFROAD_BINARY) + " run '" + shipped("steady_circle") + "' --set duration=3600s --out '" +
                          (dir / "o").string() + "' --no-plots --quiet & pid=$!; sleep 2; kill -INT $pid; wait $pid; echo $? > '" +
                          (dir / "rc").string() + "'";
  write_text(dir / "interrupt.sh", cmd + "\n");
  ASSERT_EQ(std::system(("bash '" + (dir / "interrupt.sh").string() + "'").c_str()), 0);
  EXPECT_EQ(read_text(dir / "rc"), "130\n");
  const std::string summary = read_text(dir / "o" / "summary.yaml");
  EXPECT_NE(summary.find("stop_reason: interrupted"), std::string::npos) << summary;
  EXPECT_NE(summary.find("interrupted: true"), std::string::npos);
  const std::string csv = read_text(dir / "o" / "timeseries.csv");
  ASSERT_GT(csv.size(), 100u);
  EXPECT_EQ(csv.back(), '\n');  // the last row is whole
  const auto header_commas = std::count(csv.begin(), csv.begin() + csv.find('\n'), ',');
  const std::string last_row = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_EQ(std::count(last_row.begin(), last_row.end(), ','), header_commas);
}
