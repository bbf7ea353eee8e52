// A rollover run to the hull's first ground contact (the shipped slope_turn with its mower taken
// off: the tractor alone turning uphill from along the contour of a 10 deg slope with its speed
// ramped; with the mower it slides first): it ends with named events in their order and every
// number it writes is finite; without stop.rollover_to_ground_contact the same run ends at the
// rollover rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/run/runner.h"
#include "scenarios/spec/compiled_scenario.h"
#include "tests/scenarios/command.h"
#include "vehicle/tractor.h"

namespace fs = std::filesystem;
using namespace offroad::scenarios;
using offroad::testing::read_text;
using offroad::testing::scratch_dir;
using offroad::testing::shipped_scenario;

namespace {

const SummaryEvent* first_of(const RunSummary& r, const std::string& kind) {
  for (const SummaryEvent& e : r.events)
    if (e.kind == kind) return &e;
  return nullptr;
}

// Every cell a finite number as the writer wrote it ("%.9g"; nan and inf would parse, and fail).
int non_finite_cells(const std::string& csv, std::string& header) {
  std::istringstream in(csv);
  std::getline(in, header);
  int bad = 0;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0' || !std::isfinite(v)) ++bad;
    }
  }
  return bad;
}

}  // namespace

TEST(Rollover, SlopeTurnRunsToTheHullsGroundContactWithNamedEventsAndFiniteValues) {
  const fs::path dir = scratch_dir("rollover-slope-turn");
  RunOptions options;
  options.out_dir = (dir / "out").string();
  const RunSummary r = run_scenario(compile_scenario(shipped_scenario("slope_turn"), {{"implement", ""}}), options);
  ASSERT_EQ(r.stop_reason, "ground contact");
  // In order: a wheel lifts, the rollover rule fires, the chassis passes 60 deg, the hull touches.
  const SummaryEvent* lift = first_of(r, "wheel lift-off");
  const SummaryEvent* rule = nullptr;
  const SummaryEvent* tilt = nullptr;
  for (const SummaryEvent& e : r.events) {
    if (e.kind != "rollover") continue;
    const SummaryEvent*& which = e.what == "chassis tilt" ? tilt : rule;  // the tractor's, or the stop rule's
    if (which == nullptr) which = &e;
  }
  const SummaryEvent* contact = first_of(r, "frame ground contact");
  ASSERT_NE(lift, nullptr);
  ASSERT_NE(rule, nullptr);
  ASSERT_NE(tilt, nullptr);
  ASSERT_NE(contact, nullptr);
  EXPECT_LT(lift->time_s, rule->time_s);
  EXPECT_LE(rule->time_s, tilt->time_s);
  EXPECT_LT(tilt->time_s, contact->time_s);
  EXPECT_NEAR(contact->time_s, r.end_time_s, 1e-9);  // the contact ended the run
  EXPECT_EQ(&r.events.back(), contact);
  // The part is one of the hull's, on the side the tractor rolled to (right: downhill of the
  // uphill turn), and it is just at the ground (one step's travel below it at most).
  bool named = false;
  for (std::string_view part : offroad::vehicle::Tractor::kHullPartNames) named = named || contact->what == part;
  EXPECT_TRUE(named) << contact->what;
  EXPECT_NE(contact->what.find("right"), std::string::npos) << contact->what;
  EXPECT_GE(contact->value, 0.0);
  EXPECT_LT(contact->value, 0.01);
  // The stability metrics are there; the summary's metrics are finite or undefined with a reason.
  EXPECT_GT(r.metric("lift_off_time_s"), 0.0);
  EXPECT_GT(r.metric("critical_speed_mps"), 1.0);
  for (const auto& [name, value] : r.metrics) {
    if (std::isfinite(value)) continue;
    bool explained = false;
    for (const auto& u : r.undefined) explained = explained || u.first == name;
    EXPECT_TRUE(explained) << name;
  }
  for (const SummaryEvent& e : r.events) EXPECT_TRUE(std::isfinite(e.value) && std::isfinite(e.time_s)) << e.kind;

  std::string header;
  EXPECT_EQ(non_finite_cells(read_text(dir / "out" / "timeseries.csv"), header), 0);
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "load_transfer_ratio");
  const std::string summary = read_text(dir / "out" / "summary.yaml");
  // No number written as nan or inf (YAML's .nan, .inf too): an undefined metric is null.
  const std::regex non_finite(R"((^|[^A-Za-z])[-+]?\.?(nan|inf)([^A-Za-z]|$))", std::regex::icase);
  EXPECT_FALSE(std::regex_search(summary, non_finite));
  EXPECT_NE(summary.find("stop_reason: ground contact"), std::string::npos);
}

TEST(Rollover, WithoutGroundContactAskedForTheRolloverRuleEndsTheRun) {
  const RunSummary r = run_scenario(
      compile_scenario(shipped_scenario("slope_turn"), {{"implement", ""}, {"stop.rollover_to_ground_contact", "false"}}),
      RunOptions{});
  ASSERT_EQ(r.stop_reason, "rollover");
  ASSERT_NE(first_of(r, "rollover"), nullptr);
  EXPECT_EQ(first_of(r, "frame ground contact"), nullptr);
  EXPECT_NEAR(first_of(r, "rollover")->time_s, r.end_time_s, 1e-9);
}

TEST(Rollover, TheShippedSlopeTurnMapsCheckWithEveryCase) {
  const fs::path dir = scratch_dir("check-slope-turn-map");
  for (const std::string name : {"slope_turn_map", "slope_turn_map_tractor"}) {
    const std::string path = std::string(OFFROAD_SOURCE_DIR) + "/scenarios/studies/" + name + ".yaml";
    const auto r = offroad::testing::run_offroad("check '" + path + "'", dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, path + ": ok (study '" + name + "', 42 cases)\n");
  }
}
