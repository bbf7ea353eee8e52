// The run loop (scenarios/run/run_loop.h) calls its observers as it says: before and after every
// step, on_row at the output rate and at the last step, finish and close once, in their order; a
// stop request ends the run at that step with a last row; the interrupt flag ends it before a step.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "scenarios/run/run_loop.h"
#include "scenarios/spec/compiled_scenario.h"
#include "tests/scenarios/command.h"

namespace fs = std::filesystem;
using namespace offroad::scenarios;

namespace {

// Counts its calls; asks to stop after `stop_after` steps (0: never); logs its finish and close.
class Counter : public RunObserver {
 public:
  Counter(std::string name, std::vector<std::string>& log, long stop_after = 0)
      : name_(std::move(name)), log_(log), stop_after_(stop_after) {}
  void before_step(const StepState& st, const RunSummary&) override {
    EXPECT_NEAR(st.time_s, before * st.dt_s, 1e-12);  // at the step's start
    ++before;
  }
  void after_step(const StepState& st, RunSummary& summary, StopRequest& stop) override {
    ++after;
    EXPECT_NEAR(st.time_s, after * st.dt_s, 1e-12);  // at the step's end
    if (stop_after_ > 0 && after == stop_after_) {
      summary.stop_reason = "stopped by " + name_;
      stop.stop = true;
    }
  }
  void on_row(const StepState& st) override { row_times.push_back(st.time_s); }
  void finish(const StepState&, RunSummary&) override { log_.push_back("finish " + name_); }
  void close(const RunSummary&) override { log_.push_back("close " + name_); }

  long before = 0, after = 0;
  std::vector<double> row_times;

 private:
  std::string name_;
  std::vector<std::string>& log_;
  long stop_after_;
};

CompiledScenario flat_run(const std::string& test, const std::string& extra) {
  const fs::path dir = offroad::testing::scratch_dir(test);
  const fs::path file = dir / "run.yaml";
  offroad::testing::write_text(file, "kind: scenario\nname: loop\nterrain:\n  soil: concrete-dry\ninitial:\n  speed: 2 m/s\n" + extra);
  return compile_scenario(file.string());
}

}  // namespace

TEST(RunLoop, EveryStepOnceAndARowAtTheOutputRate) {
  // 0.5 s at 2 ms: 250 steps; 50 rows a second: a row every 10 steps, at 0.02 s, 0.04 s, ... 0.5 s.
  const CompiledScenario c = flat_run("loop-rows", "duration: 0.5 s\ntime_step: 2 ms\noutput_rate: 50 Hz\n");
  Simulation sim(c, nullptr);
  std::vector<std::string> log;
  Counter a("a", log), b("b", log);
  const RunSummary s = run_loop(sim, {&a, &b});
  EXPECT_EQ(s.stop_reason, "end of time");
  EXPECT_NEAR(s.end_time_s, 0.5, 1e-12);
  EXPECT_EQ(a.before, 250);
  EXPECT_EQ(a.after, 250);
  ASSERT_EQ(a.row_times.size(), 25u);
  for (std::size_t i = 0; i < a.row_times.size(); ++i) EXPECT_NEAR(a.row_times[i], 0.02 * (i + 1), 1e-12);
  EXPECT_EQ(b.row_times, a.row_times);
  EXPECT_EQ(log, (std::vector<std::string>{"finish a", "finish b", "close a", "close b"}));
}

TEST(RunLoop, AStopRequestEndsTheRunAtThatStepWithALastRow) {
  const CompiledScenario c = flat_run("loop-stop", "duration: 1 s\ntime_step: 1 ms\noutput_rate: 100 Hz\n");
  Simulation sim(c, nullptr);
  std::vector<std::string> log;
  Counter stopper("stopper", log, 15), later("later", log);
  const RunSummary s = run_loop(sim, {&stopper, &later});
  EXPECT_EQ(s.stop_reason, "stopped by stopper");
  EXPECT_NEAR(s.end_time_s, 0.015, 1e-12);
  EXPECT_EQ(later.after, 15);  // the observers after it still see the step
  // Rows at 10 ms and at the stop, 15 ms.
  ASSERT_EQ(later.row_times.size(), 2u);
  EXPECT_NEAR(later.row_times[0], 0.010, 1e-12);
  EXPECT_NEAR(later.row_times[1], 0.015, 1e-12);
}

TEST(RunLoop, TheInterruptFlagEndsTheRunBeforeAStep) {
  const CompiledScenario c = flat_run("loop-interrupt", "duration: 1 s\n");
  Simulation sim(c, nullptr);
  std::vector<std::string> log;
  Counter a("a", log);
  const std::atomic<bool> interrupt{true};
  const RunSummary s = run_loop(sim, {&a}, &interrupt);
  EXPECT_TRUE(s.interrupted);
  EXPECT_EQ(s.stop_reason, "interrupted");
  EXPECT_EQ(s.end_time_s, 0.0);
  EXPECT_EQ(a.before, 0);
  EXPECT_EQ(a.after, 0);
  EXPECT_TRUE(a.row_times.empty());
  EXPECT_EQ(log, (std::vector<std::string>{"finish a", "close a"}));  // outputs still close
}
