#include "scenarios/run/runner.h"

#include <filesystem>
#include <limits>

#include "render/video_sink.h"
#include "scenarios/io/output_file.h"
#include "scenarios/run/metrics.h"
#include "scenarios/run/passes.h"
#include "scenarios/run/outputs.h"
#include "scenarios/run/run_events.h"
#include "scenarios/run/soil_state_outputs.h"
#include "scenarios/run/stop_rules.h"
#include "scenarios/run/tilt_table.h"
#include "scenarios/run/video.h"
#include "scenarios/spec/provenance.h"

namespace offroad::scenarios {

namespace fs = std::filesystem;

namespace {

// Every output path, checked before anything is created: a bad --video or --frames leaves no
// output folder behind.
void check_outputs(const RunOptions& o) {
  if (!o.out_dir.empty()) {
    check_output_folder("--out", o.out_dir);
    check_replaceable("--out", timeseries_path(o.out_dir));
    check_replaceable("--out", summary_path(o.out_dir));
    check_replaceable("--out", terrain_state_path(o.out_dir));
    check_replaceable("--out", rut_depth_map_path(o.out_dir));
  }
  if (!o.video_path.empty()) {
    check_writable("--video", o.video_path);
    try {
      render::require_ffmpeg();
    } catch (const std::runtime_error& e) {
      throw InputError("offroad", "--video", std::nullopt, e.what());
    }
  }
  if (!o.frames_dir.empty()) {
    check_output_folder("--frames", o.frames_dir);
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(o.frames_dir, ec))
      if (e.path().filename().string().rfind("frame_", 0) == 0) check_replaceable("--frames", e.path().string());
  }
}

}  // namespace

std::string timeseries_path(const std::string& out_dir) { return (fs::path(out_dir) / "timeseries.csv").string(); }
std::string summary_path(const std::string& out_dir) { return (fs::path(out_dir) / "summary.yaml").string(); }

RunSummary run_scenario(const CompiledScenario& compiled, const RunOptions& o) {
  check_outputs(o);
  // Folders this run makes go again if it fails before its outputs are whole (when still empty).
  std::optional<OutputFolder> out_folder, frames_folder;
  if (!o.out_dir.empty()) out_folder.emplace(o.out_dir);
  if (!o.frames_dir.empty()) frames_folder.emplace(o.frames_dir);

  vehicle::TyreMapCache own_maps;
  Simulation simulation(compiled, o.maps != nullptr ? o.maps : &own_maps);
  const Scenario& s = compiled.scenario;

  MetricsObserver metrics(simulation.scenario());
  ConeObserver cones(simulation);
  StopRules stop_rules(simulation, cones);
  StateEventThresholds thresholds;
  // On a tilt table the slide is the tilt table observer's, measured at the wheels' contacts: the
  // centre of mass moves downhill as the tractor tips too.
  if (s.terrain.shape == TerrainSpec::Shape::tilt_table) thresholds.slide_downhill_mps = std::numeric_limits<double>::infinity();
  StateEvents state_events(compiled.tractor.steering.max_angle_rad, thresholds);
  PassObserver passes;
  std::vector<RunObserver*> observers{&metrics, &cones, &stop_rules, &state_events, &passes};
  // Before the stop rules: its overturn and slide are what end a tilt table's run.
  std::optional<TiltTableObserver> tilt_table;
  if (s.terrain.shape == TerrainSpec::Shape::tilt_table)
    observers.insert(observers.begin() + 2, &tilt_table.emplace(simulation));
  std::optional<VideoObserver> video;
  if (!o.video_path.empty() || !o.frames_dir.empty()) {
    VideoOutput v;
    v.video_path = o.video_path;
    v.frames_dir = o.frames_dir;
    v.fps = o.fps > 0 ? o.fps : s.video.fps;
    v.size = {o.width > 0 ? o.width : s.video.width, o.height > 0 ? o.height : s.video.height};
    v.camera = o.camera.value_or(s.video.camera);
    observers.push_back(&video.emplace(simulation, cones, v));
  }
  std::optional<TimeSeriesWriter> series;
  std::optional<SummaryWriter> summary_file;
  if (!o.out_dir.empty()) {
    observers.push_back(&series.emplace(simulation, timeseries_path(o.out_dir)));
    observers.push_back(&summary_file.emplace(summary_path(o.out_dir), provenance_yaml(compiled)));
  }
  std::optional<TimeSeriesRecorder> series_memory;
  if (o.series != nullptr) observers.push_back(&series_memory.emplace(simulation, *o.series));
  std::optional<SoilStateWriter> soil_state_file;
  if (!o.out_dir.empty() && simulation.soil_state() != nullptr)
    observers.push_back(&soil_state_file.emplace(*simulation.soil_state(), o.out_dir));
  std::optional<ProgressLine> progress;
  if (o.progress) observers.push_back(&progress.emplace(s));
  observers.insert(observers.end(), o.extra_observers.begin(), o.extra_observers.end());

  RunSummary summary = run_loop(simulation, observers, o.interrupt);
  if (out_folder) out_folder->keep();
  if (frames_folder) frames_folder->keep();
  return summary;
}

}  // namespace offroad::scenarios
