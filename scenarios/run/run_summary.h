// What a run reports: why and when it ended, its events and its metrics (summary.yaml).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vehicle/wheel.h"

namespace offroad::scenarios {

struct SummaryEvent {
  std::string kind;   // stall, rollover, cone hit, off course, wheel lift-off, ...
  double time_s = 0.0;
  std::optional<vehicle::Wheel> wheel;  // the wheel it concerns, if one
  double value = 0.0;
  std::string what;
};

// One pass over the ground (scenarios/run/passes.h): a stretch of one direction of travel.
struct PassSummary {
  int number = 0;                        // from 1
  bool forward = true;                   // the direction of travel along the heading
  double start_s = 0.0, end_s = 0.0;
  double distance_m = 0.0;               // travelled along the heading
  double rolling_resistance_N = 0.0;     // the four wheels' compaction resistance, distance-weighted mean
  double rut_depth_m = 0.0;              // the deepest rut a wheel left, distance-weighted mean; NaN if none
};

struct RunSummary {
  std::string scenario;
  std::string stop_reason = "end of time";  // end of time, stall, rollover, off course, cone hit, interrupted, numerical trouble, ground contact
  bool interrupted = false;
  double end_time_s = 0.0;
  std::vector<SummaryEvent> events;
  // Metrics, SI, by name (written in this order to summary.yaml and to study results). A metric
  // the run leaves undefined is NaN here, with the reason in `undefined` (an empty study cell).
  std::vector<std::pair<std::string, double>> metrics;
  std::vector<std::pair<std::string, std::string>> undefined;  // metric, why it has no value
  // The state the run ended in when it is not a normal end (stuck, sliding downhill, rolled over,
  // numerical trouble): one sentence each, also printed on standard error.
  std::vector<std::string> warnings;
  std::vector<PassSummary> passes;  // with terrain memory: each pass over the ground
  int frames = 0;  // video frames written

  double metric(const std::string& name) const;  // NaN when absent
};

// The summary as YAML (what summary.yaml holds).
std::string summary_yaml(const RunSummary& summary);

}  // namespace offroad::scenarios
