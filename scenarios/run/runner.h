// Runs a scenario: builds the terrain, the world and the tractor, steps them at the scenario's fixed
// step with the inputs and drivers, checks the stop conditions, records the time series, sums up the
// manoeuvre's metrics, and renders video frames at the video rate.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "scenarios/spec/scenario.h"

namespace offroad::scenarios {

struct RunOptions {
  std::string out_dir;        // timeseries.csv, summary.yaml, plots/ go here; empty: nothing written
  bool progress = false;      // a progress line on standard error
  std::string video_path;     // MP4; empty: no video
  std::string frames_dir;     // PNG frames too; empty: none
  // Video settings given on the command line win over the scenario's.
  int fps = 0;                // 0: the scenario's
  int width = 0, height = 0;  // 0: the scenario's
  std::string camera;         // "": the scenario's
  const std::atomic<bool>* interrupt = nullptr;  // set (e.g. by SIGINT) to end the run early
  // Called once the time series and summary are in place (with the count of time-series rows),
  // before the out folder is kept: the run command's plots.
  std::function<void(long rows)> after_outputs;
};

struct SummaryEvent {
  std::string kind;   // stall, rollover, cone hit, off course, wheel lift-off, ...
  double time_s = 0.0;
  int wheel = -1;
  double value = 0.0;
  std::string what;
};

struct RunSummary {
  std::string scenario;
  std::string stop_reason = "end of time";  // end of time, stall, rollover, off course, cone hit, interrupted, numerical trouble
  bool interrupted = false;
  double end_time_s = 0.0;
  std::vector<SummaryEvent> events;
  // Metrics, SI, by name (written in this order to summary.yaml and to study results).
  std::vector<std::pair<std::string, double>> metrics;
  int frames = 0;  // video frames written

  double metric(const std::string& name) const;  // NaN when absent
};

// Throws InputError for inputs that only show when the run is assembled (an unknown soil name in a
// zone, a heightfield file that cannot be read) and std::runtime_error for I/O failures.
RunSummary run_scenario(const Scenario& scenario, const RunOptions& options);

// The summary as YAML (what summary.yaml holds).
std::string summary_yaml(const RunSummary& summary);

}  // namespace offroad::scenarios
