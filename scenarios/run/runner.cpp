#include "scenarios/run/runner.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>

#include "render/camera.h"
#include "render/image_io.h"
#include "render/output_file.h"
#include "render/renderer.h"
#include "render/video_sink.h"
#include "scenarios/spec/course.h"
#include "scenarios/run/drivers.h"
#include "scenarios/io/gnuplot.h"
#include "scenarios/io/output_file.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/spec/tractor_file.h"
#include "sim/terrain.h"
#include "sim/world.h"
#include "vehicle/tractor.h"
#include "vehicle/wheel.h"

namespace offroad::scenarios {

namespace fs = std::filesystem;
using vehicle::Wheel;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Soils by name, each loaded once; zones refer to them by index.
struct SoilTable {
  std::vector<std::string> names;
  std::vector<tyre::Soil> soils;
  int index_of(const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    soils.push_back(load_soil(name));
    names.push_back(name);
    return static_cast<int>(names.size()) - 1;
  }
};

sim::Terrain build_terrain(const TerrainSpec& t) {
  SoilTable table;
  table.index_of(t.soil);
  std::vector<int> zone_soils;
  for (const ZoneSpec& z : t.zones) zone_soils.push_back(table.index_of(z.soil));
  std::optional<sim::Terrain> terrain;
  switch (t.shape) {
    case TerrainSpec::Shape::flat: terrain = sim::Terrain::flat(table.soils); break;
    case TerrainSpec::Shape::plane:
      terrain = sim::Terrain::plane(table.soils, t.slope_rad, t.uphill_azimuth_rad);
      break;
    case TerrainSpec::Shape::heightfield: {
      const bool png = t.heightfield_file.size() > 4 && t.heightfield_file.substr(t.heightfield_file.size() - 4) == ".png";
      try {
        sim::Heightfield field =
            png ? sim::heightfield_from_png(t.heightfield_file, t.heightfield_spacing_m, t.heightfield_z_min_m,
                                            t.heightfield_z_max_m)
                : sim::heightfield_from_csv(t.heightfield_file, t.heightfield_spacing_m);
        terrain = sim::Terrain::heightfield(table.soils, std::move(field));
      } catch (const std::runtime_error& e) {
        throw InputError(std::string("offroad: error: terrain.file = '") + t.heightfield_file + "': " + e.what());
      }
      break;
    }
  }
  for (std::size_t i = 0; i < t.zones.size(); ++i)
    terrain->zones().add_polygon(t.zones[i].name, t.zones[i].polygon, zone_soils[i]);
  return std::move(*terrain);
}

// The lowest forward gear whose speed at the engine's rated speed is at least 1.25 times `speed`.
int gear_for(const vehicle::Driveline& d, double rear_radius_m, double speed_mps) {
  const int gears = static_cast<int>(d.spec().forward_ratios.size());
  for (int g = 1; g <= gears; ++g) {
    const double top = d.spec().engine.rated_speed_radps / d.overall_ratio(g) * rear_radius_m;
    if (top >= 1.25 * speed_mps) return g;
  }
  return gears;
}

// Columns of the time series, in order.
std::string timeseries_header() {
  std::string h =
      "time_s,x_m,y_m,z_m,heading_rad,forward_speed_mps,lateral_speed_mps,yaw_rate_radps,lateral_acceleration_mps2,"
      "roll_rad,pitch_rad,steer_rad,engine_speed_radps,throttle,gear,drawbar_N,path_deviation_m";
  for (Wheel w : vehicle::all_wheels) {
    for (const char* q : {"slip", "slip_angle_rad", "Fx_N", "Fy_N", "Fz_N", "Mz_Nm", "sinkage_m"}) {
      h += ",";
      h += vehicle::name(w);
      h += "_";
      h += q;
    }
  }
  return h;
}

struct Accumulator {
  double peak_lateral_acceleration = 0.0, peak_yaw_rate = 0.0, max_roll = 0.0, max_pitch = 0.0;
  double min_wheel_load = std::numeric_limits<double>::infinity();
  double max_ltr = 0.0, max_path_deviation = 0.0, sum_sq_deviation = 0.0;
  int deviation_samples = 0;
  double distance = 0.0;
  // Means over the second half of the run (a steady state, for the sideslope and circle studies).
  double half_sum_crab = 0.0, half_sum_steer = 0.0, half_sum_speed = 0.0, half_sum_yaw_rate = 0.0,
         half_sum_rear_slip = 0.0;
  int half_samples = 0;
};

// Time-series cells, as "%.9g": the first of a row, and the others with their comma.
void put_first(std::string& row, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  row += buf;
}
void put(std::string& row, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ",%.9g", v);
  row += buf;
}

}  // namespace

double RunSummary::metric(const std::string& name) const {
  for (const auto& [k, v] : metrics)
    if (k == name) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

RunSummary run_scenario(const Scenario& s, const RunOptions& o) {
  // Assemble everything first: bad input fails before any output exists.
  const sim::Terrain terrain = build_terrain(s.terrain);
  const TractorWithTyres t = load_tractor_with_tyres(s.tractor, s.tractor_overrides);
  // load_scenario refuses a front drive the tractor lacks; a Scenario built in code meets it here.
  if (s.inputs.front_drive.exceeds(0.5) && !t.tractor.driveline.front_drive_available)
    throw InputError("offroad: error: inputs.front_drive: the tractor '" + t.tractor.name +
                     "' has no front drive (driveline.front_drive_available: false)");
  const bool write = !o.out_dir.empty();
  const std::string csv_path = write ? (fs::path(o.out_dir) / "timeseries.csv").string() : "";
  // Every output path is checked before anything is created: a bad --video or --frames leaves
  // no output folder behind.
  if (write) {
    check_output_folder("--out", o.out_dir);
    check_replaceable("--out", csv_path);
    check_replaceable("--out", (fs::path(o.out_dir) / "summary.yaml").string());
  }
  render::VideoSettings video;
  video.fps = o.fps > 0 ? o.fps : s.video.fps;
  video.size = {o.width > 0 ? o.width : s.video.width, o.height > 0 ? o.height : s.video.height};
  render::CameraMode camera_mode = render::CameraMode::chase;
  render::parse_camera_mode(o.camera.empty() ? s.video.camera : o.camera, camera_mode);
  const bool rendering = !o.video_path.empty() || !o.frames_dir.empty();
  if (!o.video_path.empty()) {
    check_writable("--video", o.video_path);
    try {
      render::require_ffmpeg();
    } catch (const std::runtime_error& e) {
      throw InputError(std::string("offroad: error: --video: ") + e.what());
    }
  }
  if (!o.frames_dir.empty()) {
    check_output_folder("--frames", o.frames_dir);
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(o.frames_dir, ec))
      if (e.path().filename().string().rfind("frame_", 0) == 0) check_replaceable("--frames", e.path().string());
  }
  // Folders this run makes go again if it fails before its outputs are whole (when still empty).
  std::optional<OutputFolder> out_folder, frames_folder;
  if (write) out_folder.emplace(o.out_dir);
  if (!o.frames_dir.empty()) frames_folder.emplace(o.frames_dir);

  sim::WorldParams wp;
  wp.step_s = s.time_step_s;
  sim::World world(wp);
  vehicle::Placement placement{s.initial.x_m, s.initial.y_m, s.initial.heading_rad, s.initial.speed_mps};
  vehicle::Tractor tractor(world, terrain, t.tractor, t.front_tyre, t.rear_tyre, placement);
  vehicle::DrawbarSpec drawbar = s.drawbar;
  tractor.set_drawbar(drawbar);

  SpeedController speed_ctrl({1.0, s.speed_driver.proportional_per_mps, s.speed_driver.integral_per_m, 0.0});
  std::optional<PathFollower> follower;
  if (s.path_driver.enabled)
    follower.emplace(s.path_driver.waypoints,
                     PathFollowerParams{s.path_driver.preview_m, t.tractor.wheelbase_m, t.tractor.steering.max_angle_rad,
                                        s.path_driver.stanley ? PathLaw::stanley : PathLaw::pure_pursuit,
                                        s.path_driver.stanley_gain});
  std::optional<PathFollower> course_line;  // for the path deviation, also when driven open-loop
  if (s.course.centreline.size() >= 2) course_line.emplace(s.course.centreline, PathFollowerParams{});

  double max_target = s.initial.speed_mps;
  for (const Keyframe& k : s.speed_driver.target_mps.keys()) max_target = std::max(max_target, k.value);
  const int default_gear = gear_for(tractor.driveline(), t.rear_tyre.unloaded_radius_m, std::max(max_target, 1.0));

  RunSummary summary;
  summary.scenario = s.name;

  // Outputs stream to temporary names, renamed when the run ends (also when it is cut short); a
  // failure on the way removes them.
  std::optional<render::TemporaryFile> csv;
  std::string row;  // one time-series line, its capacity reused
  if (write) {
    csv.emplace(csv_path);
    csv->write(timeseries_header());
    csv->write("\n");
  }
  long rows = 0;

  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<render::VideoSink> sink;
  std::optional<render::CameraRig> rig;
  render::Frame frame;
  render::SceneView view;
  vehicle::PerWheel<double> spin_angle{};
  if (rendering) {
    render::RenderSettings rs;
    rs.size = video.size;
    rs.antialiasing = s.video.antialiasing == "multisample" ? render::Antialiasing::multisample
                      : s.video.antialiasing == "none"      ? render::Antialiasing::none
                                                            : render::Antialiasing::edge_filter;
    rs.samples = s.video.samples;
    // Detail around the start and the course; the apron does the rest.
    double x0 = s.initial.x_m - 30, x1 = s.initial.x_m + 30, y0 = s.initial.y_m - 30, y1 = s.initial.y_m + 30;
    for (const auto& p : s.course.centreline) {
      x0 = std::min(x0, p.x() - 15), x1 = std::max(x1, p.x() + 15), y0 = std::min(y0, p.y() - 15), y1 = std::max(y1, p.y() + 15);
    }
    // Far enough ahead for the distance the tractor can cover in the run.
    const double reach = std::max(max_target, s.initial.speed_mps) * s.duration_s + 30.0;
    const double c = std::cos(s.initial.heading_rad), sn = std::sin(s.initial.heading_rad);
    x0 = std::min(x0, s.initial.x_m + reach * c), x1 = std::max(x1, s.initial.x_m + reach * c);
    y0 = std::min(y0, s.initial.y_m + reach * sn), y1 = std::max(y1, s.initial.y_m + reach * sn);
    rs.extent = {std::max(x0, s.initial.x_m - 400), std::min(x1, s.initial.x_m + 400),
                 std::max(y0, s.initial.y_m - 400), std::min(y1, s.initial.y_m + 400), 1.0};
    renderer = std::make_unique<render::Renderer>(terrain, rs);
    render::CameraSettings cs;
    cs.mode = camera_mode;
    rig.emplace(cs);
    if (!o.video_path.empty()) {
      video.path = o.video_path;
      video.smooth_edges = renderer->edge_filter() && o.frames_dir.empty();  // see draw_frame
      sink = std::make_unique<render::VideoSink>(video);
    }
    for (const Cone& cone : s.course.cones)
      view.cones.push_back({Eigen::Vector3d(cone.position.x(), cone.position.y(),
                                            terrain.query(cone.position.x(), cone.position.y()).height_m),
                            false});
    for (const auto& p : s.course.centreline)
      view.course_world.push_back(Eigen::Vector3d(p.x(), p.y(), terrain.query(p.x(), p.y()).height_m));
  }

  const double dt = s.time_step_s;
  const long steps = std::lround(s.duration_s / dt);
  const long row_every = std::max(1L, std::lround(1.0 / (s.output_rate_hz * dt)));
  const double frame_dt = 1.0 / video.fps;
  double next_frame_t = 0.0;
  std::vector<bool> cone_hit(s.course.cones.size(), false);
  int cones_hit = 0;
  double stall_since = -1.0;
  bool stalled = false;
  Accumulator acc;
  Eigen::Vector3d last_position = tractor.position();
  double lateral_acceleration = 0.0;
  double last_row_t = 0.0;
  Eigen::Vector3d last_row_velocity = tractor.velocity();
  vehicle::TractorControls controls;
  auto wall_start = std::chrono::steady_clock::now();
  auto last_progress = wall_start;
  const Eigen::Vector2d start_xy(s.initial.x_m, s.initial.y_m);
  const Eigen::Vector2d start_heading(std::cos(s.initial.heading_rad), std::sin(s.initial.heading_rad));

  auto event = [&](std::string kind, double time, int wheel, double value, std::string what) {
    summary.events.push_back({std::move(kind), time, wheel, value, std::move(what)});
  };

  auto rear_axle_xy = [&]() {
    const Eigen::Vector3d c = 0.5 * (tractor.wheel(Wheel::rear_left).geometry().centre_world +
                                     tractor.wheel(Wheel::rear_right).geometry().centre_world);
    return Eigen::Vector2d(c.x(), c.y());
  };
  auto heading = [&]() {
    const Eigen::Vector3d x = tractor.rotation().col(0);
    return std::atan2(x.y(), x.x());
  };
  auto roll_pitch = [&](double& roll, double& pitch) {
    const Eigen::Matrix3d r = tractor.rotation();
    pitch = -std::asin(std::clamp(r(2, 0), -1.0, 1.0));
    roll = std::atan2(r(2, 1), r(2, 2));
  };

  auto draw_frame = [&](double time) {
    render::TractorView& tv = view.tractor;
    const Eigen::Matrix3d rot = tractor.rotation();
    tv.chassis_world.linear() = rot;
    tv.chassis_world.translation() = 0.5 * (tractor.wheel(Wheel::rear_left).geometry().centre_world +
                                            tractor.wheel(Wheel::rear_right).geometry().centre_world);
    tv.wheelbase_m = t.tractor.wheelbase_m;
    tv.front_axle_roll_rad = tractor.front_axle_angle_rad();
    tv.front_pivot_height_m = t.tractor.front_axle.pivot_height_m - t.rear_tyre.unloaded_radius_m;
    const vehicle::WheelSteer steer = tractor.wheel_steer();
    for (Wheel i : vehicle::all_wheels) {
      const vehicle::WheelGround& w = tractor.wheel(i);
      render::WheelView& wv = tv.wheels[i];
      const double angle = vehicle::wheel_angle_rad(steer, i);
      const Eigen::Matrix3d turned = rot * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      wv.centre_world = w.geometry().centre_world;
      wv.forward_world = turned.col(0);
      wv.axle_left_world = turned.col(1);
      wv.radius_m = is_front(i) ? t.front_tyre.unloaded_radius_m : t.rear_tyre.unloaded_radius_m;
      wv.width_m = is_front(i) ? t.front_tyre.section_width_m : t.rear_tyre.section_width_m;
      wv.spin_angle_rad = spin_angle[i];
      wv.in_contact = w.in_contact();
      wv.contact_world = w.geometry().point_world;
      wv.force_world = sim::tyre_to_world(w.geometry().frame, w.forces().force_tyre_frame);
      wv.sinkage_m = w.forces().sinkage_m;
      wv.slip = w.forces().slip;
      wv.slip_angle_rad = w.forces().slip_angle_rad;
    }
    tv.has_drawbar = drawbar.kind != vehicle::DrawbarKind::none;
    tv.hitch_world = tv.chassis_world * Eigen::Vector3d(t.tractor.hitch_x_m, 0.0,
                                                        t.tractor.hitch_height_m - t.rear_tyre.unloaded_radius_m);
    tv.drawbar_pull_N = -tractor.drawbar_force_N();
    for (std::size_t k = 0; k < cone_hit.size(); ++k) view.cones[k].hit = cone_hit[k];
    view.time_s = time;
    view.force_arrows = s.video.force_arrows;
    char l0[160], l1[160], l2[160];
    std::snprintf(l0, sizeof l0, "%s   t = %5.2f s   v = %5.1f km/h   steer = %5.1f deg   gear %d   engine %4.0f rpm",
                  s.name.c_str(), time, tractor.forward_speed_mps() * 3.6, tractor.steer_angle_rad() / kDeg,
                  controls.drive.gear, tractor.driveline().state().engine_speed_radps * 60.0 / (2 * std::numbers::pi));
    auto wheel_text = [&](Wheel i) {
      char b[64];
      std::snprintf(b, sizeof b, "%s s=%+5.2f a=%+5.1f deg", vehicle::name(i), tractor.wheel(i).forces().slip,
                    tractor.wheel(i).forces().slip_angle_rad / kDeg);
      return std::string(b);
    };
    std::snprintf(l1, sizeof l1, "%s   %s", wheel_text(Wheel::front_left).c_str(), wheel_text(Wheel::front_right).c_str());
    std::snprintf(l2, sizeof l2, "%s   %s", wheel_text(Wheel::rear_left).c_str(), wheel_text(Wheel::rear_right).c_str());
    view.hud_lines = {l0, l1, l2};
    if (cones_hit > 0) view.hud_lines.push_back("cones hit: " + std::to_string(cones_hit));
    if (!summary.events.empty()) view.hud_lines.push_back("last event: " + summary.events.back().kind);
    const render::Camera cam = rig->update(tv, frame_dt);
    // With a video only, the sink applies the edge filter on its own thread; PNG frames need the
    // finished picture here.
    if (sink && o.frames_dir.empty()) renderer->render_unfiltered(view, cam, frame);
    else renderer->render(view, cam, frame);
    if (sink) sink->write(frame);
    if (!o.frames_dir.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", summary.frames);
      render::write_png(frame, (fs::path(o.frames_dir) / name).string());
    }
    ++summary.frames;
  };

  long k = 0;
  for (; k < steps; ++k) {
    const double time = k * dt;
    if (o.interrupt != nullptr && o.interrupt->load()) {
      summary.interrupted = true;
      summary.stop_reason = "interrupted";
      break;
    }
    // Controls: drivers where enabled, the inputs' timelines otherwise.
    controls.steer_rad =
        follower ? follower->steer(rear_axle_xy(), heading(), tractor.forward_speed_mps()) : s.inputs.steer_rad.at(time);
    controls.drive.throttle = s.speed_driver.enabled
                                  ? speed_ctrl.update(s.speed_driver.target_mps.at(time), tractor.forward_speed_mps(), dt)
                                  : s.inputs.throttle.at(time);
    controls.drive.gear = s.inputs.gear.empty() ? default_gear : static_cast<int>(std::lround(s.inputs.gear.at(time)));
    controls.drive.brake_left = s.inputs.brake_left.at(time);
    controls.drive.brake_right = s.inputs.brake_right.at(time);
    controls.drive.service_brake = s.inputs.service_brake.at(time);
    controls.drive.parking_brake = s.inputs.parking_brake.at(time) > 0.5;
    controls.drive.diff_lock = s.inputs.diff_lock.at(time) > 0.5;
    controls.drive.front_drive = s.inputs.front_drive.at(time) > 0.5;
    if (!s.inputs.drawbar_pull_N.empty()) {
      drawbar.pull_N = s.inputs.drawbar_pull_N.at(time);
      if (drawbar.kind == vehicle::DrawbarKind::none) drawbar.kind = vehicle::DrawbarKind::constant;
      tractor.set_drawbar(drawbar);
    }

    if (rendering && time + 1e-12 >= next_frame_t) {
      draw_frame(time);
      next_frame_t += frame_dt;
    }

    const bool running = tractor.step(controls);
    const double now = time + dt;
    for (Wheel i : vehicle::all_wheels) spin_angle[i] += tractor.wheel_speed_radps(i) * dt;

    // Kinematics for the metrics.
    const Eigen::Vector3d v = tractor.velocity();
    const Eigen::Matrix3d rot = tractor.rotation();
    const double yaw_rate = tractor.yaw_rate_radps();
    double roll = 0.0, pitch = 0.0;
    roll_pitch(roll, pitch);
    acc.distance += (tractor.position() - last_position).norm();
    last_position = tractor.position();
    double fz_left = 0.0, fz_right = 0.0;
    for (Wheel i : vehicle::all_wheels) {
      const double fz = tractor.wheel(i).in_contact() ? tractor.wheel(i).forces().force_tyre_frame.z() : 0.0;
      (is_left(i) ? fz_left : fz_right) += fz;
      acc.min_wheel_load = std::min(acc.min_wheel_load, fz);
    }
    const double ltr = (fz_left + fz_right) > 0.0 ? (fz_left - fz_right) / (fz_left + fz_right) : 0.0;
    acc.max_ltr = std::max(acc.max_ltr, std::abs(ltr));
    acc.peak_yaw_rate = std::max(acc.peak_yaw_rate, std::abs(yaw_rate));
    acc.max_roll = std::max(acc.max_roll, std::abs(roll));
    acc.max_pitch = std::max(acc.max_pitch, std::abs(pitch));
    double deviation = 0.0;
    if (course_line) {
      course_line->track(rear_axle_xy());
      deviation = course_line->cross_track_error(rear_axle_xy());
      acc.max_path_deviation = std::max(acc.max_path_deviation, std::abs(deviation));
      acc.sum_sq_deviation += deviation * deviation;
      ++acc.deviation_samples;
    }
    const double forward = v.dot(rot.col(0)), lateral = v.dot(rot.col(1));
    if (now > 0.5 * s.duration_s) {
      acc.half_sum_crab += std::abs(forward) > 0.05 ? std::atan2(lateral, std::abs(forward)) : 0.0;
      acc.half_sum_steer += tractor.steer_angle_rad();
      acc.half_sum_speed += forward;
      acc.half_sum_yaw_rate += yaw_rate;
      acc.half_sum_rear_slip +=
          0.5 * (tractor.wheel(Wheel::rear_left).forces().slip + tractor.wheel(Wheel::rear_right).forces().slip);
      ++acc.half_samples;
    }

    // Cones: a tyre's contact within half its width plus the cone's base radius.
    for (std::size_t c = 0; c < s.course.cones.size(); ++c) {
      if (cone_hit[c]) continue;
      for (Wheel i : vehicle::all_wheels) {
        const Eigen::Vector3d p = tractor.wheel(i).geometry().point_world;
        const double half_width = 0.5 * (is_front(i) ? t.front_tyre.section_width_m : t.rear_tyre.section_width_m);
        if ((Eigen::Vector2d(p.x(), p.y()) - s.course.cones[c].position).norm() < half_width + kConeBaseRadiusM) {
          cone_hit[c] = true;
          ++cones_hit;
          event("cone hit", now, vehicle::event_number(i), static_cast<double>(c), "cone index");
          break;
        }
      }
    }

    bool stop = !running;
    if (!running) {
      summary.stop_reason = tractor.events().count(sim::EventKind::rollover) > 0 ? "rollover" : "numerical trouble";
    }
    // Rollover by roll angle, or every uphill wheel unloaded (a lift-off of one side).
    const bool left_unloaded = !tractor.wheel(Wheel::front_left).in_contact() && !tractor.wheel(Wheel::rear_left).in_contact();
    const bool right_unloaded =
        !tractor.wheel(Wheel::front_right).in_contact() && !tractor.wheel(Wheel::rear_right).in_contact();
    if (!stop && (std::abs(roll) > s.stop.rollover_roll_rad || left_unloaded || right_unloaded)) {
      event("rollover", now, -1, roll, "roll angle, rad");
      summary.stop_reason = "rollover";
      stop = true;
    }
    // Stall: forward speed below the threshold while the driven wheels slip above theirs, held.
    const double rear_slip =
        0.5 * (tractor.wheel(Wheel::rear_left).forces().slip + tractor.wheel(Wheel::rear_right).forces().slip);
    if (s.stop.stall && !stalled) {
      if (std::abs(forward) < s.stop.stall_speed_mps && rear_slip > s.stop.stall_slip) {
        if (stall_since < 0.0) stall_since = now;
        if (now - stall_since >= s.stop.stall_hold_s) {
          stalled = true;
          event("stall", stall_since, -1, tractor.steer_angle_rad(), "steer angle, rad");
          summary.metrics.push_back({"stall_time_s", stall_since});
          summary.metrics.push_back({"stall_steer_rad", tractor.steer_angle_rad()});
          summary.metrics.push_back(
              {"stall_front_left_slip_angle_rad", tractor.wheel(Wheel::front_left).forces().slip_angle_rad});
          summary.metrics.push_back(
              {"stall_front_right_slip_angle_rad", tractor.wheel(Wheel::front_right).forces().slip_angle_rad});
          summary.metrics.push_back({"stall_rear_slip", rear_slip});
          if (s.stop.stop_on_stall) {
            summary.stop_reason = "stall";
            stop = true;
          }
        }
      } else {
        stall_since = -1.0;
      }
    }
    if (!stop && course_line && s.stop.off_course && std::abs(deviation) > s.stop.off_course_m) {
      event("off course", now, -1, deviation, "path deviation, m");
      summary.stop_reason = "off course";
      stop = true;
    }
    if (!stop && s.stop.stop_on_cone_hit && cones_hit > 0) {
      summary.stop_reason = "cone hit";
      stop = true;
    }

    // A row at the output rate, and the lateral acceleration over the row interval.
    if ((k + 1) % row_every == 0 || stop) {
      const double interval = now - last_row_t;
      // The world-frame change of velocity over the row interval, projected on the chassis y axis:
      // the lateral acceleration an accelerometer on the chassis would read, less gravity.
      if (interval > 0.0) lateral_acceleration = (v - last_row_velocity).dot(rot.col(1)) / interval;
      acc.peak_lateral_acceleration = std::max(acc.peak_lateral_acceleration, std::abs(lateral_acceleration));
      last_row_t = now;
      last_row_velocity = v;
      ++rows;
      if (csv) {
        const Eigen::Vector3d p = tractor.position();
        row.clear();
        put_first(row, now);
        for (double q : {p.x(), p.y(), p.z(), heading(), forward, lateral, yaw_rate, lateral_acceleration, roll, pitch,
                         tractor.steer_angle_rad(), tractor.driveline().state().engine_speed_radps, controls.drive.throttle,
                         static_cast<double>(controls.drive.gear), tractor.drawbar_force_N(), deviation})
          put(row, q);
        for (Wheel i : vehicle::all_wheels) {
          const vehicle::WheelForces& f = tractor.wheel(i).forces();
          const bool contact = tractor.wheel(i).in_contact();
          for (double q : {f.slip, f.slip_angle_rad, contact ? f.force_tyre_frame.x() : 0.0,
                           contact ? f.force_tyre_frame.y() : 0.0, contact ? f.force_tyre_frame.z() : 0.0,
                           contact ? f.mz_Nm : 0.0, f.sinkage_m})
            put(row, q);
        }
        row += '\n';
        csv->write(row);
      }
    }

    if (o.progress) {
      const auto wall = std::chrono::steady_clock::now();
      if (wall - last_progress > std::chrono::milliseconds(250)) {
        std::fprintf(stderr, "\r%s: t = %6.2f / %.2f s", s.name.c_str(), now, s.duration_s);
        std::fflush(stderr);
        last_progress = wall;
      }
    }
    if (stop) {
      ++k;
      break;
    }
  }
  summary.end_time_s = k * dt;
  if (o.progress) std::fprintf(stderr, "\r%s: t = %6.2f / %.2f s, %s\n", s.name.c_str(), summary.end_time_s, s.duration_s,
                               summary.stop_reason.c_str());

  for (const sim::RunEvent& e : tractor.events().events())
    event(std::string(sim::to_string(e.kind)), e.time_s, e.wheel, e.value, std::string(e.what));
  std::stable_sort(summary.events.begin(), summary.events.end(),
                   [](const SummaryEvent& a, const SummaryEvent& b) { return a.time_s < b.time_s; });

  const Eigen::Vector2d end_xy = rear_axle_xy();
  const Eigen::Vector2d moved = end_xy - start_xy;
  const Eigen::Vector2d left_of_start(-start_heading.y(), start_heading.x());
  const double half = acc.half_samples > 0 ? 1.0 / acc.half_samples : 0.0;
  auto& m = summary.metrics;
  m.insert(m.begin(),
           {{"end_time_s", summary.end_time_s},
            {"distance_m", acc.distance},
            {"final_x_m", end_xy.x()},
            {"final_y_m", end_xy.y()},
            {"final_heading_rad", heading()},
            {"lateral_drift_m", moved.dot(left_of_start)},
            {"peak_lateral_acceleration_mps2", acc.peak_lateral_acceleration},
            {"peak_yaw_rate_radps", acc.peak_yaw_rate},
            {"max_roll_rad", acc.max_roll},
            {"max_pitch_rad", acc.max_pitch},
            {"min_wheel_load_N", acc.min_wheel_load},
            {"max_load_transfer_ratio", acc.max_ltr},
            {"cones_hit", static_cast<double>(cones_hit)},
            {"max_path_deviation_m", acc.max_path_deviation},
            {"rms_path_deviation_m", acc.deviation_samples > 0 ? std::sqrt(acc.sum_sq_deviation / acc.deviation_samples) : 0.0},
            {"second_half_crab_angle_rad", acc.half_sum_crab * half},
            {"second_half_steer_rad", acc.half_sum_steer * half},
            {"second_half_speed_mps", acc.half_sum_speed * half},
            {"second_half_yaw_rate_radps", acc.half_sum_yaw_rate * half},
            {"second_half_rear_slip", acc.half_sum_rear_slip * half},
            {"stalled", stalled ? 1.0 : 0.0}});

  if (sink && !sink->finish())
    std::fprintf(stderr, "offroad: note: no video: the run ended before its first frame\n");
  if (csv) {
    csv->commit();
    write_file_atomically((fs::path(o.out_dir) / "summary.yaml").string(), summary_yaml(summary));
    if (o.after_outputs) o.after_outputs(rows);
  }
  if (out_folder) out_folder->keep();
  if (frames_folder) frames_folder->keep();
  return summary;
}

std::string summary_yaml(const RunSummary& s) {
  std::ostringstream y;
  y << "# offroad run summary; SI units (names say them)\n";
  y << "scenario: " << s.scenario << "\n";
  y << "stop_reason: " << s.stop_reason << "\n";
  y << "interrupted: " << (s.interrupted ? "true" : "false") << "\n";
  y << "frames: " << s.frames << "\n";
  y << "metrics:\n";
  char buf[64];
  for (const auto& [k, v] : s.metrics) {
    std::snprintf(buf, sizeof buf, "%.9g", v);
    y << "  " << k << ": " << (std::isfinite(v) ? buf : ".nan") << "\n";
  }
  y << "events:" << (s.events.empty() ? " []" : "") << "\n";
  for (const SummaryEvent& e : s.events) {
    std::snprintf(buf, sizeof buf, "%.6g", e.time_s);
    y << "  - {kind: " << e.kind << ", time_s: " << buf;
    if (const std::optional<Wheel> w = vehicle::event_wheel(e.wheel)) y << ", wheel: " << vehicle::name(*w);
    std::snprintf(buf, sizeof buf, "%.9g", e.value);
    y << ", value: " << (std::isfinite(e.value) ? buf : ".nan") << ", what: \"" << e.what << "\"}\n";
  }
  return y.str();
}

}  // namespace offroad::scenarios
