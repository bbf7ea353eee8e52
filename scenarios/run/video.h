// Video of a run, as a run observer: at every 1/fps of simulated time a SceneView of the tractor,
// wheels, force arrows, cones, course and HUD text is drawn off-screen (render/renderer.h) and
// written to the MP4 (render/video_sink.h) and/or as PNG frames. The video is whole or absent.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "render/camera.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "render/video_sink.h"
#include "scenarios/run/run_loop.h"
#include "scenarios/run/stop_rules.h"

namespace offroad::scenarios {

struct VideoOutput {
  std::string video_path;   // MP4; empty: none
  std::string frames_dir;   // PNG frames; empty: none
  int fps = 30;
  render::FrameSize size;
  render::CameraMode camera = render::CameraMode::chase;
};

class VideoObserver : public RunObserver {
 public:
  VideoObserver(const Simulation& simulation, const ConeObserver& cones, const VideoOutput& output);
  ~VideoObserver() override;
  void before_step(const StepState& st, const RunSummary& summary) override;
  void after_step(const StepState& st, RunSummary& summary, StopRequest& stop) override;
  void finish(const StepState& st, RunSummary& summary) override;
  void close(const RunSummary& summary) override;

 private:
  void draw(const StepState& st, const RunSummary& summary);
  std::array<std::string, 3> hud_text(const StepState& st) const;

  const Simulation& sim_;
  const ConeObserver& cones_;
  VideoOutput out_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::VideoSink> sink_;
  std::optional<render::CameraRig> rig_;
  render::Frame frame_;
  render::SceneView view_;
  vehicle::PerWheel<double> spin_angle_{};
  std::array<double, 2> trailer_spin_angle_{};
  double frame_dt_ = 1.0 / 30.0;
  double next_frame_t_ = 0.0;
  int frames_ = 0;
};

}  // namespace offroad::scenarios
