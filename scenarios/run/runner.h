// Runs a compiled scenario with the standard observers (scenarios/run/run_loop.h): metrics, cones
// and stop rules always; the time series and summary when an out folder is given; video frames,
// an MP4 and the progress line when asked; and whatever extra observers the caller adds (the run
// command's plots). Every output path is checked before anything is created.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "render/camera.h"
#include "scenarios/run/outputs.h"
#include "scenarios/run/run_loop.h"
#include "scenarios/run/run_summary.h"
#include "scenarios/spec/compiled_scenario.h"
#include "vehicle/wheel_ground.h"

namespace offroad::scenarios {

struct RunOptions {
  std::string out_dir;        // timeseries.csv, summary.yaml go here; empty: nothing written
  bool progress = false;      // a progress line on standard error
  std::string video_path;     // MP4; empty: no video
  std::string frames_dir;     // PNG frames too; empty: none
  // Video settings given on the command line win over the scenario's.
  int fps = 0;                // 0: the scenario's
  int width = 0, height = 0;  // 0: the scenario's
  std::optional<render::CameraMode> camera;  // empty: the scenario's
  const std::atomic<bool>* interrupt = nullptr;  // set (e.g. by SIGINT) to end the run early
  vehicle::TyreMapCache* maps = nullptr;         // the study's store; null: the run's own
  InMemoryTimeSeries* series = nullptr;  // the time series kept here too (as the file prints it); null: not kept
  // Called after the standard observers, in order (their close after the files are in place).
  std::vector<RunObserver*> extra_observers;
};

// The out folder's files of a run.
std::string timeseries_path(const std::string& out_dir);
std::string summary_path(const std::string& out_dir);

// Throws InputError for an output path that cannot be written (before anything exists) and
// std::runtime_error for I/O failures; a failed run leaves no partial file and no folder it made.
RunSummary run_scenario(const CompiledScenario& compiled, const RunOptions& options);

}  // namespace offroad::scenarios
