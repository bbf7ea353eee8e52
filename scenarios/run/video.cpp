#include "scenarios/run/video.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "render/image_io.h"

namespace offroad::scenarios {

using vehicle::Wheel;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Terrain detail around the start and the course, and far enough ahead for the distance the
// tractor can cover in the run; the renderer's apron does the rest.
render::TerrainExtent extent_for(const Scenario& s) {
  double x0 = s.initial.x_m - 30, x1 = s.initial.x_m + 30, y0 = s.initial.y_m - 30, y1 = s.initial.y_m + 30;
  for (const auto& p : s.course.centreline) {
    x0 = std::min(x0, p.x() - 15), x1 = std::max(x1, p.x() + 15), y0 = std::min(y0, p.y() - 15), y1 = std::max(y1, p.y() + 15);
  }
  const double reach = highest_target_speed_mps(s) * s.duration_s + 30.0;
  const double c = std::cos(s.initial.heading_rad), sn = std::sin(s.initial.heading_rad);
  x0 = std::min(x0, s.initial.x_m + reach * c), x1 = std::max(x1, s.initial.x_m + reach * c);
  y0 = std::min(y0, s.initial.y_m + reach * sn), y1 = std::max(y1, s.initial.y_m + reach * sn);
  return {std::max(x0, s.initial.x_m - 400), std::min(x1, s.initial.x_m + 400), std::max(y0, s.initial.y_m - 400),
          std::min(y1, s.initial.y_m + 400), 1.0};
}

}  // namespace

VideoObserver::VideoObserver(const Simulation& simulation, const ConeObserver& cones, const VideoOutput& output)
    : sim_(simulation), cones_(cones), out_(output), frame_dt_(1.0 / output.fps) {
  const Scenario& s = sim_.scenario();
  render::RenderSettings rs;
  rs.size = out_.size;
  rs.antialiasing = s.video.antialiasing;
  rs.samples = s.video.samples;
  rs.extent = extent_for(s);
  renderer_ = std::make_unique<render::Renderer>(sim_.terrain(), rs);
  render::CameraSettings cs;
  cs.mode = out_.camera;
  rig_.emplace(cs);
  if (!out_.video_path.empty()) {
    render::VideoSettings video;
    video.fps = out_.fps;
    video.size = out_.size;
    video.path = out_.video_path;
    video.smooth_edges = renderer_->edge_filter() && out_.frames_dir.empty();  // see draw
    sink_ = std::make_unique<render::VideoSink>(video);
  }
  const sim::Terrain& terrain = sim_.terrain();
  for (const Cone& cone : s.course.cones)
    view_.cones.push_back(
        {Eigen::Vector3d(cone.position.x(), cone.position.y(), terrain.query(cone.position.x(), cone.position.y()).height_m),
         false});
  for (const auto& p : s.course.centreline)
    view_.course_world.push_back(Eigen::Vector3d(p.x(), p.y(), terrain.query(p.x(), p.y()).height_m));
}

VideoObserver::~VideoObserver() = default;

void VideoObserver::before_step(const StepState& st, const RunSummary& summary) {
  if (st.time_s + 1e-12 < next_frame_t_) return;
  draw(st, summary);
  next_frame_t_ += frame_dt_;
}

void VideoObserver::after_step(const StepState& st, RunSummary&, StopRequest&) {
  for (Wheel w : vehicle::all_wheels) spin_angle_[w] += sim_.tractor().wheel_speed_radps(w) * st.dt_s;
  if (const vehicle::Trailer* trailer = sim_.trailer())
    for (vehicle::TrailerWheel w : vehicle::all_trailer_wheels)
      trailer_spin_angle_[vehicle::index(w)] += trailer->wheel_speed_radps(w) * st.dt_s;
}

void VideoObserver::finish(const StepState&, RunSummary& summary) { summary.frames = frames_; }

void VideoObserver::close(const RunSummary&) {
  if (sink_ && !sink_->finish()) std::fprintf(stderr, "offroad: note: no video: the run ended before its first frame\n");
}

std::array<std::string, 3> VideoObserver::hud_text(const StepState& st) const {
  const vehicle::Tractor& t = sim_.tractor();
  char l0[160], l1[160], l2[160];
  std::snprintf(l0, sizeof l0, "%s   t = %5.2f s   v = %5.1f km/h   steer = %5.1f deg   gear %d   engine %4.0f rpm",
                sim_.scenario().name.c_str(), st.time_s, t.forward_speed_mps() * 3.6, t.steer_angle_rad() / kDeg,
                st.controls->drive.gear, t.driveline().state().engine_speed_radps * 60.0 / (2 * std::numbers::pi));
  auto wheel_text = [&](Wheel w) {
    char b[64];
    std::snprintf(b, sizeof b, "%s s=%+5.2f a=%+5.1f deg", vehicle::name(w), t.wheel(w).forces().slip,
                  t.wheel(w).forces().slip_angle_rad / kDeg);
    return std::string(b);
  };
  std::snprintf(l1, sizeof l1, "%s   %s", wheel_text(Wheel::front_left).c_str(), wheel_text(Wheel::front_right).c_str());
  std::snprintf(l2, sizeof l2, "%s   %s", wheel_text(Wheel::rear_left).c_str(), wheel_text(Wheel::rear_right).c_str());
  return {l0, l1, l2};
}

namespace {

// A wheel as the renderer draws it: where it is, which way it points (`axes`: its heading and its
// axle, columns 0 and 1), its tyre's size, its spin and the ground's force on it.
void fill_wheel_view(render::WheelView& wv, const vehicle::WheelGround& w, const Eigen::Matrix3d& axes,
                     const tyre::TyreSpec& tyre, double spin_angle_rad) {
  wv.centre_world = w.geometry().centre_world;
  wv.forward_world = axes.col(0);
  wv.axle_left_world = axes.col(1);
  wv.radius_m = tyre.unloaded_radius_m;
  wv.width_m = tyre.section_width_m;
  wv.spin_angle_rad = spin_angle_rad;
  wv.in_contact = w.in_contact();
  wv.contact_world = w.geometry().point_world;
  wv.force_world = sim::tyre_to_world(w.geometry().frame, w.forces().force_tyre_frame);
  wv.sinkage_m = w.forces().sinkage_m;
  wv.slip = w.forces().slip;
  wv.slip_angle_rad = w.forces().slip_angle_rad;
}

}  // namespace

void VideoObserver::draw(const StepState& st, const RunSummary& summary) {
  const vehicle::Tractor& tractor = sim_.tractor();
  const CompiledScenario& c = sim_.compiled();
  render::TractorView& tv = view_.tractor;
  const Eigen::Matrix3d rot = tractor.rotation();
  tv.chassis_world.linear() = rot;
  tv.chassis_world.translation() = 0.5 * (tractor.wheel(Wheel::rear_left).geometry().centre_world +
                                          tractor.wheel(Wheel::rear_right).geometry().centre_world);
  tv.wheelbase_m = c.tractor.wheelbase_m;
  tv.front_axle_roll_rad = tractor.front_axle_angle_rad();
  tv.front_pivot_height_m = c.tractor.front_axle.pivot_height_m - c.rear_tyre.unloaded_radius_m;
  const vehicle::WheelSteer steer = tractor.wheel_steer();
  for (Wheel i : vehicle::all_wheels) {
    const vehicle::WheelGround& w = tractor.wheel(i);
    render::WheelView& wv = tv.wheels[i];
    const double angle = vehicle::wheel_angle_rad(steer, i);
    const Eigen::Matrix3d turned = rot * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const tyre::TyreSpec& tyre = is_front(i) ? c.front_tyre : c.rear_tyre;
    fill_wheel_view(wv, w, turned, tyre, spin_angle_[i]);
  }
  tv.has_drawbar = tractor.drawbar().kind != vehicle::DrawbarKind::none;
  tv.hitch_world = tv.chassis_world * Eigen::Vector3d(c.tractor.hitch_x_m, 0.0,
                                                      c.tractor.hitch_height_m - c.rear_tyre.unloaded_radius_m);
  tv.drawbar_pull_N = -tractor.drawbar_force_N();
  tv.implement_count = 0;
  for (const vehicle::Mount m : {vehicle::Mount::rear, vehicle::Mount::front})
    if (const vehicle::MountedImplement* implement = tractor.implement(m)) {
      render::ImplementView& iv = tv.implements[static_cast<std::size_t>(tv.implement_count++)];
      iv.pose.linear() = implement->rotation();
      iv.pose.translation() = implement->position();
      iv.size = vehicle::implement_box_size(implement->spec());
    }
  if (const vehicle::Trailer* trailer = sim_.trailer()) {
    // The trailer: its body frame at the axle's middle, a box over the payload's length (or the
    // drawbar's half when it carries none) and a little narrower than the track, its two wheels.
    render::TrailerView& trv = view_.trailer;
    const vehicle::TrailerSpec& ts = c.trailer;
    trv.present = true;
    const Eigen::Matrix3d r = trailer->rotation();
    trv.body_world.linear() = r;
    trv.body_world.translation() = trailer->axle_centre_world();
    const double length = ts.payload_length_m > 0.0 ? ts.payload_length_m : 0.5 * ts.drawbar_length_m;
    trv.box_rear_m = ts.payload_cg_ahead_of_axle_m - 0.5 * length;
    trv.box_front_m = ts.payload_cg_ahead_of_axle_m + 0.5 * length;
    trv.box_width_m = std::max(ts.payload_width_m, ts.axle.track_m - c.trailer_tyre.section_width_m - 0.1);
    trv.box_bottom_m = c.trailer_tyre.unloaded_radius_m * 0.4;
    trv.box_top_m = trv.box_bottom_m + std::max(0.5, ts.payload_height_m + 0.2);
    trv.eye_world = trailer->position() + r * (Eigen::Vector3d(ts.drawbar_length_m, 0.0, ts.hitch_eye_height_m) - trailer->mass().cg);
    for (vehicle::TrailerWheel i : vehicle::all_trailer_wheels) {
      const vehicle::WheelGround& w = trailer->wheel(i);
      render::WheelView& wv = trv.wheels[vehicle::index(i)];
      fill_wheel_view(wv, w, r, c.trailer_tyre, trailer_spin_angle_[vehicle::index(i)]);
    }
  }
  for (std::size_t k = 0; k < cones_.hit().size(); ++k) view_.cones[k].hit = cones_.hit()[k];
  view_.time_s = st.time_s;
  // The ruts as the soil keeps them (nullptr without memory: the renderer paints bands); the
  // Simulation owns the state and outlives the video.
  view_.soil_state = sim_.soil_state();
  view_.force_arrows = sim_.scenario().video.force_arrows;
  const std::array<std::string, 3> hud = hud_text(st);
  view_.hud_lines = {hud[0], hud[1], hud[2]};
  if (const vehicle::MountedImplement* rear = tractor.implement(vehicle::Mount::rear)) {
    char line[128];
    std::snprintf(line, sizeof line, "%s   lift %.2f m   draft %.1f kN", rear->spec().name.c_str(), rear->lift_m(),
                  rear->draft_N() / 1000.0);
    view_.hud_lines.push_back(line);
  }
  if (sim_.scenario().terrain.shape == TerrainSpec::Shape::tilt_table) {
    // The picture is turned with gravity (render::Camera::up_world): the platform tilts under a
    // level sky; its angle is told too.
    char tilt[64];
    std::snprintf(tilt, sizeof tilt, "tilt table %5.2f deg", st.platform_angle_rad / kDeg);
    view_.hud_lines.push_back(tilt);
  }
  if (cones_.hits() > 0) view_.hud_lines.push_back("cones hit: " + std::to_string(cones_.hits()));
  if (!summary.events.empty()) view_.hud_lines.push_back("last event: " + summary.events.back().kind);
  render::Camera cam = rig_->update(tv, frame_dt_);
  if (sim_.scenario().terrain.shape == TerrainSpec::Shape::tilt_table) cam.up_world = -sim_.gravity().normalized();
  // With a video only, the sink applies the edge filter on its own thread; PNG frames need the
  // finished picture here.
  if (sink_ && out_.frames_dir.empty()) renderer_->render_unfiltered(view_, cam, frame_);
  else renderer_->render(view_, cam, frame_);
  if (sink_) sink_->write(frame_);
  if (!out_.frames_dir.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", frames_);
    render::write_png(frame_, (std::filesystem::path(out_.frames_dir) / name).string());
  }
  ++frames_;
}

}  // namespace offroad::scenarios
