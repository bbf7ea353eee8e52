// The tilt table (terrain.shape: tilt_table; scenarios/run/tilt_table.h) through the whole run:
// the shipped scenarios/tilt_table.yaml with a near-rigid tractor (tests/scenarios/run/tilt_table:
// the default tractor on tyres ten times stiffer vertically and in their standstill tread spring,
// Jurkat-Brady on both axles, which on a hard surface is Coulomb friction) against the stability
// triangle's closed form, written here from the tractor file's figures alone; sliding at atan(mu);
// static equilibrium while the platform holds still; the platform's schedule; the keys' errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include "scenarios/run/runner.h"
#include "scenarios/run/tilt_table.h"
#include "scenarios/spec/compiled_scenario.h"
#include "scenarios/spec/run_metrics.h"
#include "tests/scenarios/command.h"
#include "tests/support/record.h"

namespace fs = std::filesystem;
using namespace offroad::scenarios;
using offroad::testing::run_offroad;
using offroad::testing::scratch_dir;
using offroad::testing::shipped_scenario;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string fixture(const std::string& name) {
  return std::string(OFFROAD_SOURCE_DIR) + "/tests/scenarios/run/tilt_table/" + name;
}

const std::vector<Override> kStiff = {{"tractor", fixture("stiff-tractor.yaml")}};

std::vector<Override> with(std::vector<Override> a, const std::vector<Override>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The stability triangle of an oscillating-axle tractor (vehicle frame: x ahead of the rear axle,
// y left, z up from the platform; the left side uphill). The front axle's own mass goes to the
// platform through the front wheels (it swings on its pivot) and takes no part; the chassis (the
// rest) tips about the axis through the downhill rear contact R = (0, -T_r/2, 0) and the pivot
// P = (L, 0, h_p). Gravity g (0, -sin b, -cos b) has no moment about that axis when
//   g . (a x r) = 0,  a = P - R = (L, T_r/2, h_p),  r = c - R = (x, T_r/2, z):
//   a x r = (T_r/2 (z - h_p), h_p x - L z, T_r/2 (L - x)),
//   sin b (L z - h_p x) = cos b T_r/2 (L - x)  ->  tan b = (T_r/2)(L - x) / (L z - h_p x).
struct Chassis {
  double mass, x, z;
};

// A mass the chassis carries rigidly (a mounted implement, ballast): its mass and centre in the
// vehicle frame (x ahead of the rear axle, z up from the platform; on the centre line).
struct Carried {
  double mass, x, z;
};

// The front axle's centre of mass at its wheel-centre height: R less the static deflection under the
// front wheel load (half the front axle's share of the weight of tractor and carried masses; the
// deflection is linear up to the tyre file's rated load).
double front_axle_height(const CompiledScenario& c, const std::vector<Carried>& carried) {
  const offroad::vehicle::TractorSpec& s = c.tractor;
  double m = s.mass_kg, mx = s.mass_kg * s.cg_ahead_of_rear_axle_m;
  for (const Carried& k : carried) m += k.mass, mx += k.mass * k.x;
  const double front_wheel_N = 0.5 * 9.81 * mx / s.wheelbase_m;
  return c.front_tyre.unloaded_radius_m - front_wheel_N * c.front_tyre.deflection_m / c.front_tyre.rated_load_N;
}

Chassis chassis_without_front_axle(const CompiledScenario& c, const std::vector<Carried>& carried = {}) {
  const offroad::vehicle::TractorSpec& s = c.tractor;
  const double m_a = s.front_axle.mass_kg, z_a = front_axle_height(c, carried);
  double m = s.mass_kg - m_a, mx = s.mass_kg * s.cg_ahead_of_rear_axle_m - m_a * s.wheelbase_m,
         mz = s.mass_kg * s.cg_height_m - m_a * z_a;
  for (const Carried& k : carried) m += k.mass, mx += k.mass * k.x, mz += k.mass * k.z;
  return {m, mx / m, mz / m};
}

double first_stage_deg(const CompiledScenario& c, const std::vector<Carried>& carried = {}) {
  const offroad::vehicle::TractorSpec& s = c.tractor;
  const Chassis ch = chassis_without_front_axle(c, carried);
  const double l = s.wheelbase_m, half = 0.5 * s.rear.track_m, hp = s.front_axle.pivot_height_m;
  return std::atan2(half * (l - ch.x), l * ch.z - hp * ch.x) / kDeg;
}

// The second stage: the chassis rolled about R-P until its roll relative to the axle (the
// component of the rotation along the hinge, the chassis's x) reaches the oscillation stop; then
// the whole tractor is one body on three wheels and tips about the downhill contacts R and
// F = (L, -T_f/2, 0). The platform angle at which the weight of chassis (rolled) and axle has no
// moment about R-F.
double second_stage_deg(const CompiledScenario& c, const std::vector<Carried>& carried = {}) {
  const offroad::vehicle::TractorSpec& s = c.tractor;
  const Chassis ch = chassis_without_front_axle(c, carried);
  const double l = s.wheelbase_m, m_a = s.front_axle.mass_kg, z_a = front_axle_height(c, carried);
  const Eigen::Vector3d r0(0.0, -0.5 * s.rear.track_m, 0.0), p(l, 0.0, s.front_axle.pivot_height_m);
  const Eigen::Vector3d f(l, -0.5 * s.front.track_m, 0.0);
  const Eigen::Vector3d a1 = (p - r0).normalized();
  const Eigen::AngleAxisd roll(s.front_axle.oscillation_stop_rad / a1.x(), a1);  // uphill side up
  const Eigen::Vector3d c_rolled = r0 + roll * (Eigen::Vector3d(ch.x, 0.0, ch.z) - r0);
  const Eigen::Vector3d whole = (ch.mass * c_rolled + m_a * Eigen::Vector3d(l, 0.0, z_a)) / (ch.mass + m_a);
  const Eigen::Vector3d a2 = (f - r0).normalized(), r = whole - r0;
  // sin b (r x (0,-1,0)).a2 + cos b (r x (0,0,-1)).a2 = 0
  const double my = r.cross(Eigen::Vector3d(0, -1, 0)).dot(a2), mz = r.cross(Eigen::Vector3d(0, 0, -1)).dot(a2);
  return std::atan2(-mz, my) / kDeg;
}

double deg(const RunSummary& r, const char* metric) { return r.metric(metric) / kDeg; }

}  // namespace

TEST(TiltTable, PlatformAngleHoldsThenRisesAtTheRateToTheLargestAngle) {
  TerrainSpec t;
  t.tilt_hold_s = 2.0;
  t.tilt_rate_radps = 0.5 * kDeg;
  t.tilt_max_rad = 10.0 * kDeg;
  EXPECT_EQ(platform_angle_rad(t, 0.0), 0.0);
  EXPECT_EQ(platform_angle_rad(t, 2.0), 0.0);
  EXPECT_NEAR(platform_angle_rad(t, 12.0), 5.0 * kDeg, 1e-15);
  EXPECT_EQ(platform_angle_rad(t, 40.0), 10.0 * kDeg);
  // Gravity leans away from the rising side (+y by default), magnitude kept.
  const Eigen::Vector3d g = platform_gravity(t, 30.0 * kDeg, 9.81);
  EXPECT_NEAR(g.norm(), 9.81, 1e-12);
  EXPECT_NEAR(g.x(), 0.0, 1e-12);
  EXPECT_NEAR(g.y(), -9.81 * 0.5, 1e-12);
  t.uphill_azimuth_rad = 0.0;  // the +x edge rises: gravity leans to -x
  EXPECT_NEAR(platform_gravity(t, 30.0 * kDeg, 9.81).x(), -9.81 * 0.5, 1e-12);
}

TEST(TiltTable, TheUphillRearWheelUnloadsAndTheTractorOverturnsAtTheStabilityTriangleAngle) {
  const CompiledScenario c =
      compile_scenario(shipped_scenario("tilt_table"), with(kStiff, {{"terrain.soil", fixture("platform-mu-1.2.yaml")}}));
  const double first = first_stage_deg(c), second = second_stage_deg(c);
  // The default tractor's figures (the stiff tyre's deflection moves the axle's height by 36 mm).
  EXPECT_NEAR(first, 33.44, 0.01);
  // Past the first stage the chassis rolls onto the axle's 11 deg stop with its centre of mass
  // already beyond the second stage's axis (30.4 < 33.4 deg): it overturns at once, and the
  // overturn angle is the first stage's.
  EXPECT_NEAR(second, 30.39, 0.01);
  ASSERT_LT(second, first);

  const RunSummary r = run_scenario(c, RunOptions{});
  EXPECT_EQ(r.stop_reason, "overturn");
  EXPECT_EQ(r.metric("unloaded_wheel"), 2.0);  // rl: the uphill rear wheel
  EXPECT_NEAR(deg(r, "lift_off_angle_rad"), first, 1.0);
  EXPECT_NEAR(deg(r, "overturn_angle_rad"), first, 1.0);
  EXPECT_GE(deg(r, "overturn_angle_rad"), deg(r, "lift_off_angle_rad"));
  EXPECT_TRUE(std::isnan(r.metric("slide_angle_rad")));
  // Static until the lift: the centre of mass moves downhill only by the tyres' compliance (the
  // stiff treads take 16 kN of slope pull at about 15 mm, the chassis's lean on its tyres 4 mm).
  EXPECT_LT(r.metric("creep_before_lift_off_m"), 0.025);
  for (const SummaryEvent& e : r.events) EXPECT_NE(e.kind, "numerical trouble");
  for (const auto& [name, value] : r.metrics) {
    if (std::isfinite(value)) continue;
    const bool explained = std::any_of(r.undefined.begin(), r.undefined.end(), [&](const auto& u) { return u.first == name; });
    EXPECT_TRUE(explained) << name;
  }
  offroad::test::record("tilt table, stiff tractor", "unloaded at %.2f deg, overturned at %.2f deg; closed form %.2f deg (second stage %.2f deg); creep %.1f mm",
                        deg(r, "lift_off_angle_rad"), deg(r, "overturn_angle_rad"), first, second,
                        1e3 * r.metric("creep_before_lift_off_m"));
}

TEST(TiltTable, WithASmallAxleStopTheTractorHoldsOnTheStopAndOverturnsAtTheSecondStage) {
  // A 1 deg oscillation stop: the chassis rolls only that far once the rear wheel lifts, its centre
  // of mass stays inside the second stage's axis, and it holds up to that stage's angle.
  const CompiledScenario c = compile_scenario(
      shipped_scenario("tilt_table"),
      with(kStiff, {{"terrain.soil", fixture("platform-mu-1.2.yaml")}, {"tractor.front_axle.oscillation_stop", "1 deg"}}));
  const double first = first_stage_deg(c), second = second_stage_deg(c);
  EXPECT_NEAR(second, 37.85, 0.01);
  ASSERT_GT(second, first + 2.0);
  const RunSummary r = run_scenario(c, RunOptions{});
  EXPECT_EQ(r.stop_reason, "overturn");
  EXPECT_NEAR(deg(r, "lift_off_angle_rad"), first, 1.0);
  EXPECT_NEAR(deg(r, "overturn_angle_rad"), second, 1.0);
  offroad::test::record("tilt table, 1 deg axle stop", "unloaded at %.2f deg (first stage %.2f), overturned at %.2f deg (second stage %.2f)",
                        deg(r, "lift_off_angle_rad"), first, deg(r, "overturn_angle_rad"), second);
}

TEST(TiltTable, WithAMountedImplementOrFrontWeightsTheirMassJoinsTheChassis) {
  // The plough on the three-point hitch, lifted 0.5 m out of work (out of the soil: no draft), and
  // 600 kg of front weights: both ride on the chassis, so the closed form takes them into the
  // chassis's centre of mass: the plough's at the lower-link points' x less its cg_distance and
  // its cg_height plus the lift; the weights' at ballast.front_weights_x and _height. Their weight
  // on the front axle also presses the front tyres (the axle's height in the closed form).
  const std::vector<Override> platform = with(kStiff, {{"terrain.soil", fixture("platform-mu-1.2.yaml")}});
  struct Case {
    std::vector<Override> set;
    double expected_deg;  // the closed form, for the record of the figures
  };
  for (const Case& k : {Case{{{"implement", "plough-3-furrow"}, {"inputs.lift", "0.5 m"}}, 36.48},
                        Case{{{"tractor.ballast.front_weights", "600 kg"}}, 31.20}}) {
    const CompiledScenario c = compile_scenario(shipped_scenario("tilt_table"), with(platform, k.set));
    std::vector<Carried> carried;
    if (c.scenario.implements.rear.empty()) {
      const offroad::vehicle::BallastSpec& b = c.tractor.ballast;
      carried.push_back({b.front_weights_kg, b.front_weights_x_m, b.front_weights_height_m});
    } else {
      const offroad::vehicle::ImplementSpec& i = *c.rear_implement;
      carried.push_back({i.mass_kg, c.tractor.three_point.x_m - i.cg_distance_m, i.cg_height_m + 0.5});
    }
    const double first = first_stage_deg(c, carried), second = second_stage_deg(c, carried);
    EXPECT_NEAR(first, k.expected_deg, 0.01) << k.set.front().path;
    // The plough's second stage lies below its first: over at once, as without. The front weights'
    // lies 1.5 deg above: statically it would hold on the axle's stop, but the roll it gathers on
    // the way there carries it over (as with a 3 deg stop, docs/models.md 13.3): the first stage's
    // angle again.
    EXPECT_LT(second, first + 2.0) << k.set.front().path;
    const RunSummary r = run_scenario(c, RunOptions{});
    EXPECT_EQ(r.stop_reason, "overturn") << k.set.front().path;
    EXPECT_NEAR(deg(r, "lift_off_angle_rad"), first, 1.0) << k.set.front().path;
    EXPECT_NEAR(deg(r, "overturn_angle_rad"), first, 1.0) << k.set.front().path;
    offroad::test::record("tilt table, stiff tractor with " + k.set.front().value,
                          "unloaded at %.2f deg, overturned at %.2f deg; closed form %.2f deg (second stage %.2f)",
                          deg(r, "lift_off_angle_rad"), deg(r, "overturn_angle_rad"), first, second);
  }
}

TEST(TiltTable, WithLowFrictionTheTractorSlidesFirstAtTheFrictionAngle) {
  // Wet asphalt: mu = 0.5, atan(0.5) = 26.6 deg, well below the 33.4 deg of the stability triangle.
  const RunSummary r = run_scenario(compile_scenario(shipped_scenario("tilt_table"), with(kStiff, {{"terrain.soil", "asphalt-wet"}})), RunOptions{});
  EXPECT_EQ(r.stop_reason, "slide");
  EXPECT_NEAR(deg(r, "slide_angle_rad"), std::atan(0.5) / kDeg, 1.0);
  EXPECT_TRUE(std::isnan(r.metric("lift_off_angle_rad")));
  EXPECT_TRUE(std::isnan(r.metric("overturn_angle_rad")));
  offroad::test::record("tilt table, mu 0.5", "slides at %.2f deg (atan mu %.2f deg)", deg(r, "slide_angle_rad"), std::atan(0.5) / kDeg);
}

namespace {

// The whole tractor's centre of mass when the platform reached its largest angle, and at the end.
class HoldWatch : public RunObserver {
 public:
  explicit HoldWatch(double reached_s) : reached_s_(reached_s) {}
  void after_step(const StepState& st, RunSummary&, StopRequest&) override {
    if (!reached_ && st.time_s >= reached_s_) {
      reached_ = true;
      at_reached = st.tractor->cg_position();
    }
    at_end = st.tractor->cg_position();
  }
  Eigen::Vector3d at_reached = Eigen::Vector3d::Zero(), at_end = Eigen::Vector3d::Zero();

 private:
  double reached_s_;
  bool reached_ = false;
};

}  // namespace

TEST(TiltTable, TheDefaultTractorStandsStillWhileThePlatformHoldsAt25Degrees) {
  // The shipped scenario as it is (spoke tyres on dry concrete), the platform stopped at 25 deg
  // (below its 31.5 deg lift-off) at 52 s and held: static equilibrium means no drop and no creep
  // during the hold, whatever the tyres' compliance took on the way up. The first 2 s of the hold
  // are left out: the treads' deflection lags the tilting by about 2 mm and catches up then.
  // What remains is the brakes' regularisation (a held wheel turns at most lock_speed, 1e-5 rad/s,
  // 0.14 mm of rim in 18 s): the bound is 0.1 mm in 18 s.
  const CompiledScenario c =
      compile_scenario(shipped_scenario("tilt_table"), {{"terrain.tilt_max", "25 deg"}, {"duration", "72 s"}});
  HoldWatch watch(54.0);
  RunOptions o;
  o.extra_observers = {&watch};
  const RunSummary r = run_scenario(c, o);
  EXPECT_EQ(r.stop_reason, "end of time");
  EXPECT_TRUE(std::isnan(r.metric("lift_off_angle_rad")));
  EXPECT_TRUE(std::isnan(r.metric("slide_angle_rad")));
  EXPECT_NEAR(deg(r, "final_platform_angle_rad"), 25.0, 1e-9);
  const double moved = (watch.at_end - watch.at_reached).norm();
  EXPECT_LT(moved, 1e-4);
  offroad::test::record("tilt table, held at 25 deg", "centre of mass moved %.3g mm in 18 s of hold (%.1f mm downhill on the way up)",
                        1e3 * moved, 1e3 * r.metric("creep_before_lift_off_m"));
}

TEST(TiltTable, MetricsComeAfterTheRunMetricsOnlyOnATiltTable) {
  const RunSummary r = run_scenario(
      compile_scenario(shipped_scenario("tilt_table"), with(kStiff, {{"terrain.tilt_max", "1 deg"}, {"duration", "3 s"}})), RunOptions{});
  ASSERT_EQ(r.metrics.size(), kRunMetrics.size() + kTiltTableMetrics.size());
  for (std::size_t i = 0; i < kTiltTableMetrics.size(); ++i) EXPECT_EQ(r.metrics[kRunMetrics.size() + i].first, kTiltTableMetrics[i]);
  // The angle of the last step, which began at 3 s - dt: (1 s - 1 ms) of tilting at 0.5 deg/s.
  EXPECT_NEAR(deg(r, "final_platform_angle_rad"), 0.5 * 0.999, 1e-9);
  auto why = [&](const std::string& metric) {
    for (const auto& [k, v] : r.undefined)
      if (k == metric) return v;
    return std::string("(defined)");
  };
  EXPECT_EQ(why("overturn_angle_rad"), "the platform did not tilt far enough (terrain.tilt_max, or the run's duration)");
  EXPECT_EQ(why("unloaded_wheel"), "no wheel unloaded");
  EXPECT_EQ(why("creep_before_lift_off_m"), "(defined)");
  const RunSummary flat = run_scenario(
      compile_scenario(shipped_scenario("tilt_table"), with(kStiff, {{"terrain.shape", "flat"}, {"duration", "0.1 s"}})), RunOptions{});
  EXPECT_EQ(flat.metrics.size(), kRunMetrics.size());
}

TEST(TiltTable, BadKeysAreOneLineWithTheRule) {
  const fs::path dir = scratch_dir("tilt-table-keys");
  const std::string file = shipped_scenario("tilt_table");
  auto error_of = [&](const std::string& set) {
    const auto res = run_offroad("run " + file + " --set '" + set + "' --out '" + (dir / "out").string() + "' --no-plots", dir);
    EXPECT_EQ(res.exit_code, 2) << set;
    EXPECT_FALSE(fs::exists(dir / "out")) << set;
    return res.err;
  };
  EXPECT_EQ(error_of("terrain.tilt_rate=0deg/s"),
            "--set terrain.tilt_rate: error: terrain.tilt_rate = '0deg/s': must be in (0 rad/s, 0.0872665 rad/s]\n");
  EXPECT_EQ(error_of("terrain.tilt_rate=-1deg/s"),
            "--set terrain.tilt_rate: error: terrain.tilt_rate = '-1deg/s': must be in (0 rad/s, 0.0872665 rad/s]\n");
  EXPECT_EQ(error_of("terrain.tilt_max=0deg"), "--set terrain.tilt_max: error: terrain.tilt_max = '0deg': must be in (0 deg, 80 deg]\n");
  EXPECT_EQ(error_of("terrain.tilt_hold=-1s"), "--set terrain.tilt_hold: error: terrain.tilt_hold = '-1s': must be >= 0 s\n");
  EXPECT_EQ(error_of("terrain.soil=sandy-loam-table-4.1"),
            "--set terrain.soil: error: terrain.soil = 'sandy-loam-table-4.1': a tilt table's platform is a hard surface: "
            "name a soil with surface: hard\n");
  // In a file, at the value's place; a zone of soft soil on the platform too.
  for (const auto& [name, message] :
       {std::pair<std::string, std::string>{"bad-rate.yaml", ":5:14: error: terrain.tilt_rate = '0 deg/s': must be in (0 rad/s, 0.0872665 rad/s]"},
        {"soft-platform.yaml", ":7:26: error: terrain.zones[0].soil = 'sandy-loam-table-4.1': a tilt table's platform is a hard "
                               "surface: name a soil with surface: hard"}}) {
    const auto res = run_offroad("check " + fixture(name), dir);
    EXPECT_EQ(res.exit_code, 2) << name;
    EXPECT_EQ(res.err, fixture(name) + message + "\n");
  }
}

TEST(TiltTable, TheShippedScenarioOverturnsTheDefaultTractorBelowTheRigidClosedForm) {
  const CompiledScenario c = compile_scenario(shipped_scenario("tilt_table"));
  const RunSummary r = run_scenario(c, RunOptions{});
  EXPECT_EQ(r.stop_reason, "overturn");
  std::vector<std::string> kinds;
  for (const SummaryEvent& e : r.events) kinds.push_back(e.kind);
  // The uphill rear wheel unloads and leaves the platform, then the front uphill wheel, then it is over.
  EXPECT_EQ(kinds, (std::vector<std::string>{"wheel unloaded", "wheel lift-off", "wheel lift-off", "overturn"}));
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.metric("unloaded_wheel"), 2.0);
  // The default tyres' compliance lowers the angles (the chassis leans towards the valley on them;
  // 1.8 deg in tests/vehicle/test_tilt_table.cpp), it cannot raise them.
  const double rigid = first_stage_deg(c);
  EXPECT_NEAR(rigid, 33.34, 0.01);
  EXPECT_LT(deg(r, "lift_off_angle_rad"), rigid);
  EXPECT_GT(deg(r, "lift_off_angle_rad"), rigid - 2.5);
  EXPECT_LT(deg(r, "overturn_angle_rad"), rigid);
  EXPECT_GE(deg(r, "overturn_angle_rad"), deg(r, "lift_off_angle_rad"));
  offroad::test::record("tilt table, shipped", "unloaded at %.2f deg, overturned at %.2f deg; rigid closed form %.2f deg",
                        deg(r, "lift_off_angle_rad"), deg(r, "overturn_angle_rad"), rigid);
}

TEST(TiltTable, TheOverturnMapFollowsTheStabilityTriangleOverTheRearTrack) {
  // Three cases of scenarios/studies/overturn_map.yaml (its study file checked whole): on the
  // tilt-platform soil every case tips, rear wheel first, below the rigid closed form by the
  // default tyres' compliance, and the angle rises with the track.
  const fs::path dir = scratch_dir("overturn-map");
  const std::string study = std::string(OFFROAD_SOURCE_DIR) + "/scenarios/studies/overturn_map.yaml";
  const auto checked = run_offroad("check " + study, dir);
  EXPECT_EQ(checked.exit_code, 0);
  EXPECT_EQ(checked.out, study + ": ok (study 'overturn_map', 24 cases)\n");
  offroad::vehicle::TyreMapCache maps;
  RunOptions o;
  o.maps = &maps;
  double last = 0.0;
  for (const char* track : {"1.4 m", "1.8 m", "2.1 m"}) {
    const CompiledScenario c =
        compile_scenario(shipped_scenario("tilt_table"), {{"terrain.soil", "tilt-platform"}, {"tractor.rear.track", track}});
    const RunSummary r = run_scenario(c, o);
    const double rigid = first_stage_deg(c), overturn = deg(r, "overturn_angle_rad");
    EXPECT_EQ(r.stop_reason, "overturn") << track;
    EXPECT_EQ(r.metric("unloaded_wheel"), 2.0) << track;
    EXPECT_LT(overturn, rigid) << track;
    EXPECT_GT(overturn, rigid - 2.5) << track;
    EXPECT_GT(overturn, last) << track;
    last = overturn;
    offroad::test::record(std::string("overturn map, rear track ") + track, "overturned at %.2f deg; rigid closed form %.2f deg", overturn, rigid);
  }
}
