// Each metric (scenarios/run/metrics.h) and each state event (scenarios/run/run_events.h) on a
// scripted sequence of step states whose answers follow from the script by hand: a constant
// velocity gives the crab angle atan2(v, u) and the distance |v| t, fixed wheel loads give the load
// transfer ratio, a sine gives its peak and its root mean square amp / sqrt(2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "scenarios/run/metrics.h"
#include "scenarios/run/run_events.h"
#include "scenarios/spec/run_metrics.h"

using namespace offroad::scenarios;
using offroad::vehicle::Wheel;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 0.01;

// Steps 1..steps of a scripted run through `observers`, the state of step k set by `script` at
// time k dt (the loop's after-step time); then finish, as run_loop does, with `stop_reason`.
RunSummary scripted_run(long steps, const std::function<void(StepState&)>& script,
                        std::vector<RunObserver*> observers, const std::string& stop_reason = "end of time") {
  RunSummary summary;
  summary.stop_reason = stop_reason;  // as a stop rule would have set it
  StepState st;
  st.dt_s = kDt;
  for (long k = 1; k <= steps; ++k) {
    st.time_s = k * kDt;
    script(st);
    StopRequest stop;
    for (RunObserver* o : observers) o->after_step(st, summary, stop);
    for (RunObserver* o : observers) o->on_row(st);
  }
  summary.end_time_s = steps * kDt;
  for (RunObserver* o : observers) o->finish(st, summary);
  return summary;
}

bool has_undefined(const RunSummary& s, const std::string& metric, const std::string& why) {
  for (const auto& [m, w] : s.undefined)
    if (m == metric) return w == why;
  return false;
}

// Moving at 1 m/s forward and 1 m/s to the left (a crab of 45 deg) until `until_s`, then creeping
// sideways at `creep_mps`.
std::function<void(StepState&)> at_45_deg_until(double until_s, double creep_mps) {
  return [=](StepState& st) {
    const bool moving = st.time_s <= until_s + 1e-9;
    st.forward_mps = moving ? 1.0 : 0.0;
    st.lateral_mps = moving ? 1.0 : creep_mps;
    st.speed_over_ground_mps = std::hypot(st.forward_mps, st.lateral_mps);
  };
}

Scenario ten_seconds() {
  Scenario s;
  s.duration_s = 10.0;
  s.initial = {1.0, 2.0, 0.0, 0.0};
  return s;
}

}  // namespace

TEST(Metrics, EachMetricOfAScriptedRunIsItsHandWorkedValue) {
  const Scenario s = ten_seconds();
  MetricsObserver metrics(s);
  const double u = 2.0, v = 0.5;  // m/s along the chassis x and y; heading 0, so world x and y
  const RunSummary r = scripted_run(1000,
      [&](StepState& st) {
        const double t = st.time_s;
        st.position = {1.0 + u * t, 2.0 + v * t, 0.8};
        st.rear_axle_xy = {1.0 + u * t - 1.2, 2.0 + v * t};
        st.heading_rad = 0.0;
        st.forward_mps = u;
        st.lateral_mps = v;
        st.speed_over_ground_mps = std::hypot(u, v);
        st.yaw_rate_radps = 0.3 * std::sin(2.0 * kPi * t);  // whole periods: peak 0.3
        st.roll_rad = -0.05;
        st.pitch_rad = 0.02;
        st.steer_rad = t > 5.0 ? 0.2 : 0.1;
        st.rear_slip = t > 5.0 ? 0.3 : 0.1;
        st.has_course = true;
        st.path_deviation_m = 0.4 * std::sin(2.0 * kPi * t);  // rms 0.4 / sqrt(2) over whole periods
        st.lateral_acceleration_mps2 = std::lround(t / kDt) == 300 ? -1.5 : 0.25;
        st.wheel_load_N[Wheel::front_left] = 10.0;
        st.wheel_load_N[Wheel::front_right] = 20.0;
        st.wheel_load_N[Wheel::rear_left] = 30.0;
        st.wheel_load_N[Wheel::rear_right] = 40.0;
        // Terrain memory: ruts left behind each wheel; the rear right never reaches soft soil.
        st.memory = true;
        st.rut_left_m[Wheel::front_left] = 0.02;
        st.rut_left_m[Wheel::front_right] = t > 5.0 ? 0.05 : 0.03;
        st.rut_left_m[Wheel::rear_left] = t > 2.0 ? 0.01 : std::nan("");
        st.rut_left_m[Wheel::rear_right] = std::nan("");
      },
      {&metrics});

  EXPECT_DOUBLE_EQ(r.metric("end_time_s"), 10.0);
  // The first state seen is the start: 999 steps of (u, v) dt.
  EXPECT_NEAR(r.metric("distance_m"), 999 * kDt * std::hypot(u, v), 1e-9);
  EXPECT_NEAR(r.metric("final_x_m"), 1.0 + 20.0 - 1.2, 1e-9);
  EXPECT_NEAR(r.metric("final_y_m"), 2.0 + 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.metric("final_heading_rad"), 0.0);
  EXPECT_NEAR(r.metric("lateral_drift_m"), 5.0, 1e-9);  // the rear axle's y from the start (1, 2)
  EXPECT_DOUBLE_EQ(r.metric("peak_lateral_acceleration_mps2"), 1.5);
  EXPECT_NEAR(r.metric("peak_yaw_rate_radps"), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(r.metric("max_roll_rad"), 0.05);
  EXPECT_DOUBLE_EQ(r.metric("max_pitch_rad"), 0.02);
  EXPECT_DOUBLE_EQ(r.metric("min_wheel_load_N"), 10.0);
  EXPECT_DOUBLE_EQ(r.metric("max_load_transfer_ratio"), 0.2);  // |(10 + 30) - (20 + 40)| / 100
  EXPECT_DOUBLE_EQ(r.metric("cones_hit"), 0.0);
  EXPECT_NEAR(r.metric("max_path_deviation_m"), 0.4, 1e-12);
  EXPECT_NEAR(r.metric("rms_path_deviation_m"), 0.4 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r.metric("second_half_crab_angle_rad"), std::atan2(v, u), 1e-12);
  EXPECT_NEAR(r.metric("second_half_steer_rad"), 0.2, 1e-12);
  EXPECT_NEAR(r.metric("second_half_speed_mps"), u, 1e-12);
  EXPECT_NEAR(r.metric("second_half_yaw_rate_radps"), 0.0, 1e-12);
  EXPECT_NEAR(r.metric("second_half_rear_slip"), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(r.metric("stalled"), 0.0);
  // Ruts: the deepest left anywhere, and each wheel's mean weighted by the distance of its steps
  // (all steps but the first, which has no distance, travel the same): the front right's 499
  // steps at 3 cm up to t = 5 s and 500 at 5 cm after.
  EXPECT_DOUBLE_EQ(r.metric("max_rut_depth_m"), 0.05);
  EXPECT_NEAR(r.metric("fl_rut_depth_m"), 0.02, 1e-12);
  EXPECT_NEAR(r.metric("fr_rut_depth_m"), (499 * 0.03 + 500 * 0.05) / 999.0, 1e-12);
  EXPECT_NEAR(r.metric("rl_rut_depth_m"), 0.01, 1e-12);
  EXPECT_TRUE(std::isnan(r.metric("rr_rut_depth_m")));
  // Every wheel stays on the ground, and the rear axle moves atan(0.5 / 2) = 14 deg off its
  // heading, below the slide-off angle: no lift-off, no slide-off, no critical speed.
  ASSERT_EQ(r.undefined.size(), 9u);
  EXPECT_TRUE(has_undefined(r, "rr_rut_depth_m", "the wheel left no rut on soft soil (it did not roll on one)"));
  for (const char* m : {"lift_off_time_s", "lift_off_roll_rad", "lift_off_lateral_acceleration_mps2", "lift_off_speed_mps",
                        "lift_off_load_transfer_ratio", "lift_off_wheel"})
    EXPECT_TRUE(has_undefined(r, m, "no wheel lifted off the ground")) << m;
  EXPECT_TRUE(has_undefined(r, "slide_off_time_s", "the tractor did not slide"));
  EXPECT_TRUE(has_undefined(r, "critical_speed_mps", "no wheel lifted off and the tractor did not slide"));
  ASSERT_EQ(r.metrics.size(), kRunMetrics.size());
  for (std::size_t i = 0; i < kRunMetrics.size(); ++i) EXPECT_EQ(r.metrics[i].first, kRunMetrics[i]);
}

// The stability metrics on a script: a turn at yaw rate 0.5 rad/s with the speed rising 1 m/s per
// second from 1 m/s; the left wheels' loads fall linearly from 10 kN at t = 0 to 0 at t = 4 s while
// the right wheels' rise by as much, and the rear left leaves the ground at step 301 (t = 3.01 s).
// At that state: speed 4.01 m/s, centripetal acceleration 0.5 x 5.01, roll 0.1 t, the load
// transfer ratio (F_right - F_left) / (F_right + F_left) with the rear left off the ground. The
// rear axle moves along the heading, then from t = 6 s at 40 deg off it (a slide-off): the
// critical speed is the lift-off's, the first of the two.
TEST(Metrics, LiftOffAndSlideOffAreTheStateAtTheirFirstStep) {
  const Scenario s = ten_seconds();
  MetricsObserver metrics(s);
  Eigen::Vector2d rear(0.0, 0.0);
  auto script = [&](StepState& st) {
    const double t = st.time_s;
    const double speed = 1.0 + t;
    st.speed_over_ground_mps = speed;
    st.forward_mps = speed;
    st.yaw_rate_radps = 0.5;
    st.roll_rad = 0.1 * t;
    st.heading_rad = 0.3;
    const double off = t > 6.0 - 1e-9 ? 40.0 * kPi / 180.0 : 0.0;
    rear += speed * kDt * Eigen::Vector2d(std::cos(0.3 + off), std::sin(0.3 + off));
    st.rear_axle_xy = rear;
    const double left = std::max(0.0, 10e3 * (1.0 - t / 4.0));
    for (Wheel w : offroad::vehicle::all_wheels) {
      const bool is_left = offroad::vehicle::is_left(w);
      st.in_contact[w] = !(w == Wheel::rear_left && std::lround(t / kDt) >= 301);
      st.wheel_load_N[w] = !st.in_contact[w] ? 0.0 : is_left ? left : 20e3 - left;
    }
  };
  const RunSummary r = scripted_run(1000, script, {&metrics});
  const double t = 3.01;
  // At 3.01 s the front left carries 10 kN (1 - 3.01/4) = 2475 N, the rear left nothing, each right
  // wheel 20 kN - 2475 N.
  const double fl = 2475.0, right = 2.0 * (20e3 - fl);
  EXPECT_NEAR(r.metric("lift_off_time_s"), t, 1e-9);
  EXPECT_NEAR(r.metric("lift_off_roll_rad"), 0.1 * t, 1e-12);
  EXPECT_NEAR(r.metric("lift_off_speed_mps"), 1.0 + t, 1e-12);
  EXPECT_NEAR(r.metric("lift_off_lateral_acceleration_mps2"), 0.5 * (1.0 + t), 1e-12);
  EXPECT_NEAR(r.metric("lift_off_load_transfer_ratio"), (right - fl) / (right + fl), 1e-9);
  EXPECT_EQ(r.metric("lift_off_wheel"), 2.0);  // the rear left: fl 0, fr 1, rl 2, rr 3
  EXPECT_NEAR(r.metric("slide_off_time_s"), 6.0, 1e-9);
  EXPECT_NEAR(r.metric("critical_speed_mps"), 1.0 + t, 1e-12);
}

// With the wheels all down, the slide-off alone gives the critical speed.
TEST(Metrics, WithoutALiftOffTheCriticalSpeedIsTheSlideOffs) {
  const Scenario s = ten_seconds();
  MetricsObserver metrics(s);
  Eigen::Vector2d rear(0.0, 0.0);
  auto script = [&](StepState& st) {
    const double t = st.time_s;
    st.speed_over_ground_mps = 2.0 + 0.5 * t;
    st.heading_rad = 0.0;
    // 25 deg off the heading until 3 s (below the slide-off angle), 35 deg after.
    const double off = (t > 3.0 + 1e-9 ? 35.0 : 25.0) * kPi / 180.0;
    rear += 2.0 * kDt * Eigen::Vector2d(std::cos(off), std::sin(off));
    st.rear_axle_xy = rear;
    for (Wheel w : offroad::vehicle::all_wheels) {
      st.in_contact[w] = true;
      st.wheel_load_N[w] = 5e3;
    }
  };
  const RunSummary r = scripted_run(1000, script, {&metrics});
  EXPECT_NEAR(r.metric("slide_off_time_s"), 3.01, 1e-9);
  EXPECT_NEAR(r.metric("critical_speed_mps"), 2.0 + 0.5 * 3.01, 1e-12);
  EXPECT_TRUE(std::isnan(r.metric("lift_off_time_s")));
  EXPECT_DOUBLE_EQ(r.metric("max_load_transfer_ratio"), 0.0);
}

TEST(Metrics, LoadTransferRatioIsRightMinusLeftOverTheSum) {
  offroad::vehicle::PerWheel<double> fz{};
  fz[Wheel::front_left] = 1.0;
  fz[Wheel::front_right] = 2.0;
  fz[Wheel::rear_left] = 3.0;
  fz[Wheel::rear_right] = 6.0;
  EXPECT_DOUBLE_EQ(load_transfer_ratio(fz), (8.0 - 4.0) / 12.0);
  EXPECT_DOUBLE_EQ(load_transfer_ratio(offroad::vehicle::PerWheel<double>{}), 0.0);
}

TEST(Metrics, CrabAngleOfATractorSlidingSidewaysIsNearMinus90DegNotZero) {
  // The bogged tractor: forward 0.004 m/s, sliding sideways at 0.063 m/s.
  const Scenario s = ten_seconds();
  MetricsObserver metrics(s);
  const RunSummary r = scripted_run(1000,
      [](StepState& st) {
        st.forward_mps = 0.004;
        st.lateral_mps = -0.063;
        st.speed_over_ground_mps = std::hypot(0.004, 0.063);
      },
      {&metrics});
  EXPECT_NEAR(r.metric("second_half_crab_angle_rad"), std::atan2(-0.063, 0.004), 1e-12);
  EXPECT_LT(r.metric("second_half_crab_angle_rad"), -80.0 * kPi / 180.0);
}

TEST(Metrics, CrabAngleIsUndefinedWithItsReasonWhenTheTractorStandsForMostOfTheSecondHalf) {
  const Scenario s = ten_seconds();
  MetricsObserver metrics(s);
  // Moving at 1 m/s sideways-and-forward for the second half's first 200 steps, then standing.
  const RunSummary r = scripted_run(1000, at_45_deg_until(7.0, 0.01), {&metrics});
  EXPECT_TRUE(std::isnan(r.metric("second_half_crab_angle_rad")));
  EXPECT_TRUE(has_undefined(r, "second_half_crab_angle_rad",
                            "the speed over ground was below 0.05 m/s at 300 of the second half's 500 steps"));
}

TEST(Metrics, CrabAngleIsTheMeanOverTheStepsWhereItIsDefined) {
  const Scenario s = ten_seconds();
  MetricsObserver metrics(s);
  // The second half: 400 steps at 45 deg, then 100 standing still (undefined, not 0).
  const RunSummary r = scripted_run(1000, at_45_deg_until(9.0, 0.0), {&metrics});
  EXPECT_NEAR(r.metric("second_half_crab_angle_rad"), kPi / 4.0, 1e-12);
}

TEST(Metrics, PathDeviationWithoutACourseAndThePeakWithoutARowAreUndefined) {
  const Scenario s = ten_seconds();  // the observer keeps a reference to it
  MetricsObserver metrics(s);
  RunSummary summary;
  StepState st;
  StopRequest stop;
  st.time_s = kDt;
  metrics.after_step(st, summary, stop);  // no course; on_row never called
  summary.end_time_s = kDt;
  metrics.finish(st, summary);
  for (const char* m : {"max_path_deviation_m", "rms_path_deviation_m"}) {
    EXPECT_TRUE(std::isnan(summary.metric(m))) << m;
    EXPECT_TRUE(has_undefined(summary, m, "the scenario has no course centreline to deviate from")) << m;
  }
  EXPECT_TRUE(std::isnan(summary.metric("peak_lateral_acceleration_mps2")));
  EXPECT_TRUE(has_undefined(summary, "peak_lateral_acceleration_mps2",
                            "the run has no time-series row (it is measured over the row interval)"));
  // Every metric without a value has its reason.
  for (const auto& [name, value] : summary.metrics) {
    if (std::isfinite(value)) continue;
    EXPECT_TRUE(std::any_of(summary.undefined.begin(), summary.undefined.end(),
                            [&](const auto& u) { return u.first == name; }))
        << name;
  }
}

TEST(Metrics, SecondHalfMeansAreUndefinedWhenTheRunEndsBeforeHalfItsDuration) {
  const Scenario s = ten_seconds();
  MetricsObserver metrics(s);
  const RunSummary r = scripted_run(300, [](StepState& st) { st.speed_over_ground_mps = st.forward_mps = 1.0; },
                                    {&metrics});
  for (const char* m : {"second_half_crab_angle_rad", "second_half_steer_rad", "second_half_speed_mps",
                        "second_half_yaw_rate_radps", "second_half_rear_slip"}) {
    EXPECT_TRUE(std::isnan(r.metric(m))) << m;
    EXPECT_TRUE(has_undefined(r, m, "the run ended before half its duration")) << m;
  }
  EXPECT_DOUBLE_EQ(r.metric("end_time_s"), 3.0);
}

// --- state events ------------------------------------------------------------------------------

namespace {

std::vector<SummaryEvent> of_kind(const RunSummary& r, const std::string& kind) {
  std::vector<SummaryEvent> out;
  for (const SummaryEvent& e : r.events)
    if (e.kind == kind) out.push_back(e);
  return out;
}

// Stuck from 2 s to 5 s, moving again, a 0.5 s stand at 6 s (too short), stuck from 7 s to the end.
void stuck_script(StepState& st) {
  const double t = st.time_s;
  const bool stuck = (t >= 2.0 - 1e-9 && t < 5.0) || (t >= 6.0 - 1e-9 && t < 6.5) || t >= 7.0 - 1e-9;
  st.forward_mps = stuck ? 0.01 : 1.5;
  st.rear_slip = stuck ? 0.97 : 0.1;
  st.rear_rim_speed_mps = stuck ? 1.0 : 1.6;
}

}  // namespace

TEST(StateEvents, StuckFiresOncePerEpisodeHeldForOneSecondAtTheTimeItBegan) {
  StateEvents events(0.7);
  const RunSummary r = scripted_run(1000, stuck_script, {&events});
  const std::vector<SummaryEvent> stuck = of_kind(r, "stuck");
  ASSERT_EQ(stuck.size(), 2u);
  EXPECT_NEAR(stuck[0].time_s, 2.0, 1e-9);
  EXPECT_NEAR(stuck[1].time_s, 7.0, 1e-9);
  EXPECT_DOUBLE_EQ(stuck[0].value, 0.97);
  // The run ends stuck: an abnormal end, said in one sentence.
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "the run ended stuck: forward speed 0.01 m/s with the rear wheels' mean slip 0.97, since 7.000 s");
}

TEST(StateEvents, WheelsThatDoNotTurnAreNotStuckAndAStallStopIsNoAbnormalEnd) {
  {
    StateEvents events(0.7);  // braked to a stand: slip is high but the rims stand still
    const RunSummary r = scripted_run(1000,
        [](StepState& st) {
          st.forward_mps = 0.0;
          st.rear_slip = 1.0;
          st.rear_rim_speed_mps = 0.0;
        },
        {&events});
    EXPECT_TRUE(of_kind(r, "stuck").empty());
    EXPECT_TRUE(r.warnings.empty());
  }
  for (const char* reason : {"stall", "end of time"}) {
    // Stuck from 7 s to the end: a stop by the stall rule is the end it looked for, any other is not.
    StateEvents events(0.7);
    const RunSummary r = scripted_run(1000, stuck_script, {&events}, reason);
    EXPECT_EQ(r.warnings.size(), std::string(reason) == "stall" ? 0u : 1u) << reason;
  }
}

TEST(StateEvents, AStuckSpellTooShortToCountIsNoAbnormalEnd) {
  // Stuck for the last 0.5 s only: less than the 1 s that makes it a stuck event, so no warning.
  StateEvents events(0.7);
  const RunSummary r = scripted_run(
      1000,
      [](StepState& st) {
        const bool stuck = st.time_s > 9.5 + 1e-9;
        st.forward_mps = stuck ? 0.01 : 1.5;
        st.rear_slip = stuck ? 0.97 : 0.1;
        st.rear_rim_speed_mps = 1.0;
      },
      {&events});
  EXPECT_TRUE(of_kind(r, "stuck").empty());
  EXPECT_TRUE(r.warnings.empty());
}

TEST(StateEvents, SlidingDownhillNeedsTheMotionMostlySidewaysAndDown) {
  StateEvents events(0.7);
  // 0 to 3 s driving along the slope with a little downhill drift (a crab below 45 deg): no slide;
  // from 3 s sliding sideways down at 0.2 m/s.
  const RunSummary r = scripted_run(1000,
      [](StepState& st) {
        const bool sliding = st.time_s >= 3.0 - 1e-9;
        st.forward_mps = sliding ? 0.05 : 2.0;
        st.lateral_mps = sliding ? -0.2 : -0.1;
        st.downhill_mps = sliding ? 0.2 : 0.1;
      },
      {&events});
  const std::vector<SummaryEvent> slides = of_kind(r, "sliding downhill");
  ASSERT_EQ(slides.size(), 1u);
  EXPECT_NEAR(slides[0].time_s, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(slides[0].value, 0.2);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "the run ended sliding downhill at 0.2 m/s (forward speed 0.05 m/s), since 3.000 s");
}

TEST(StateEvents, SteeringAtItsStopFiresOnReachingItAndAgainOnlyAfterLeavingItByOneDegree) {
  const double stop = 40.0 * kPi / 180.0;
  StateEvents events(stop);
  // At the stop from 1 s, jitter of 0.5 deg below it (still at the stop), back to 30 deg at 4 s,
  // at the opposite stop from 6 s.
  const RunSummary r = scripted_run(1000,
      [&](StepState& st) {
        const double t = st.time_s;
        if (t < 1.0 - 1e-9) st.steer_rad = stop * t;
        else if (t < 4.0 - 1e-9) st.steer_rad = (static_cast<long>(t * 100) % 2 == 0) ? stop : stop - 0.5e-3;
        else if (t < 6.0 - 1e-9) st.steer_rad = 30.0 * kPi / 180.0;
        else st.steer_rad = -stop;
      },
      {&events});
  const std::vector<SummaryEvent> at_stop = of_kind(r, "steering at stop");
  ASSERT_EQ(at_stop.size(), 2u);
  EXPECT_NEAR(at_stop[0].time_s, 1.0, 1e-9);
  EXPECT_NEAR(at_stop[1].time_s, 6.0, 1e-9);
  EXPECT_DOUBLE_EQ(at_stop[1].value, -stop);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(StateEvents, HeldConditionCountsAfterItsHoldOnceAndIsArmedAgainByABreak) {
  HeldCondition c(0.5);
  EXPECT_FALSE(c.update(true, 1.0));
  EXPECT_TRUE(c.holding());
  EXPECT_FALSE(c.update(true, 1.49));
  EXPECT_TRUE(c.update(true, 1.5));
  EXPECT_FALSE(c.update(true, 2.0));  // once
  EXPECT_DOUBLE_EQ(c.began_s(), 1.0);
  EXPECT_FALSE(c.update(false, 2.1));
  EXPECT_FALSE(c.holding());
  EXPECT_FALSE(c.update(true, 3.0));
  EXPECT_TRUE(c.update(true, 3.5));
  EXPECT_DOUBLE_EQ(c.began_s(), 3.0);
}
