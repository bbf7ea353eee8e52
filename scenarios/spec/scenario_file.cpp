#include "scenarios/spec/scenario_file.h"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "scenarios/spec/course.h"
#include "scenarios/io/output_file.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/spec/tractor_file.h"
#include "sim/terrain.h"

namespace offroad::scenarios {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Dimension kPerSecond{0, 0, -1, 0};
const Dimension kSecondPerMetre{0, -1, 1, 0};

// A timeline: a single value (constant), or {interpolation: step|linear, keys: [[t, v], ...]}.
Timeline read_timeline(MapReader& r, std::string_view key, const Dimension& d, const Rule& rule) {
  if (!r.has(key)) {
    r.quantity(key, d, 0.0, Rule::any());  // marks the key as known
    return {};
  }
  if (!r.is_mapping(key)) {
    // Booleans (parking_brake: true) read as 1 and 0.
    const std::string text = r.text(key, "");
    if (text == "true" || text == "false") return Timeline::constant(text == "true" ? 1.0 : 0.0);
    return Timeline::constant(r.quantity(key, d, 0.0, rule));
  }
  MapReader t = r.section(key);
  const bool linear = t.choice("interpolation", {"step", "linear"}, "step") == "linear";
  const std::vector<std::vector<double>> keys = t.rows("keys", {dim::time, d});
  if (keys.empty()) t.fail("keys", "(empty)", "a timeline needs at least one [time, value] keyframe");
  std::vector<Keyframe> frames;
  for (const auto& k : keys) {
    if (!frames.empty() && !(k[0] > frames.back().time_s))
      t.fail("keys", format_for_humans(k[0], dim::time), "keyframe times must increase strictly");
    if (!rule.holds(k[1])) t.fail("keys", format_for_humans(k[1], d), rule.text(d));
    frames.push_back({k[0], k[1]});
  }
  t.finish();
  return Timeline(std::move(frames), linear ? Timeline::Interpolation::linear : Timeline::Interpolation::step);
}

std::vector<Eigen::Vector2d> read_points(MapReader& r, std::string_view key) {
  std::vector<Eigen::Vector2d> pts;
  for (const auto& row : r.rows(key, {dim::length, dim::length})) pts.push_back({row[0], row[1]});
  return pts;
}

void read_terrain(MapReader r, TerrainSpec& t, const std::string& folder) {
  const std::string shape = r.choice("shape", {"flat", "plane", "heightfield"}, "flat");
  t.shape = shape == "plane" ? TerrainSpec::Shape::plane
            : shape == "heightfield" ? TerrainSpec::Shape::heightfield
                                     : TerrainSpec::Shape::flat;
  t.slope_rad = r.quantity("slope", dim::angle, 0.0, Rule::between(0.0, 60.0 * kDeg));
  t.uphill_azimuth_rad = r.quantity("uphill_azimuth", dim::angle, t.uphill_azimuth_rad, Rule::any());
  if (t.shape == TerrainSpec::Shape::heightfield) {
    const std::string file = r.required_text("file");
    t.heightfield_file = file;
    if (!t.heightfield_file.empty() && t.heightfield_file.front() != '/')
      t.heightfield_file = (std::filesystem::path(folder) / t.heightfield_file).string();
    try {
      sim::check_heightfield_file(t.heightfield_file);  // its size, from the PNG header, before any decoding
    } catch (const std::runtime_error& e) {
      r.fail("file", file, e.what());
    }
    t.heightfield_spacing_m = r.quantity("spacing", dim::length, 1.0, Rule::positive());
    t.heightfield_z_min_m = r.quantity("z_min", dim::length, 0.0, Rule::any());
    t.heightfield_z_max_m = r.quantity("z_max", dim::length, 1.0, Rule::any());
  } else {
    r.text("file", "");
    r.quantity("spacing", dim::length, 1.0, Rule::any());
    r.quantity("z_min", dim::length, 0.0, Rule::any());
    r.quantity("z_max", dim::length, 1.0, Rule::any());
  }
  t.soil = r.text("soil", t.soil);
  t.soil_origin = {r.where("soil"), r.key_name("soil")};
  t.file_origin = {r.where("file"), r.key_name("file")};
  for (MapReader z : r.sections("zones")) {
    ZoneSpec zone;
    zone.name = z.required_text("name");
    zone.soil = z.required_text("soil");
    zone.soil_origin = {z.where("soil"), z.key_name("soil")};
    const auto corners = read_points(z, "rectangle");
    const auto polygon = read_points(z, "polygon");
    if (!corners.empty() == !polygon.empty()) z.fail("rectangle", "", "give a rectangle [[x0, y0], [x1, y1]] or a polygon");
    if (!corners.empty()) {
      if (corners.size() != 2) z.fail("rectangle", std::to_string(corners.size()) + " points", "two corners");
      const Eigen::Vector2d lo = corners[0].cwiseMin(corners[1]), hi = corners[0].cwiseMax(corners[1]);
      if (!(hi.x() > lo.x() && hi.y() > lo.y())) z.fail("rectangle", "", "the corners must span an area");
      zone.polygon = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
      zone.polygon_origin = {z.where("rectangle"), z.key_name("rectangle")};
    } else {
      if (polygon.size() < 3) z.fail("polygon", std::to_string(polygon.size()) + " points", "at least 3 points");
      zone.polygon = polygon;
      zone.polygon_origin = {z.where("polygon"), z.key_name("polygon")};
    }
    z.finish();
    t.zones.push_back(std::move(zone));
  }
  r.finish();
}

void read_drawbar(MapReader r, vehicle::DrawbarSpec& d) {
  const std::string kind = r.choice("kind", {"none", "constant", "speed-dependent", "asabe-d497"}, "none");
  d.kind = kind == "constant"          ? vehicle::DrawbarKind::constant
           : kind == "speed-dependent" ? vehicle::DrawbarKind::speed_dependent
           : kind == "asabe-d497"      ? vehicle::DrawbarKind::asabe_d497
                                       : vehicle::DrawbarKind::none;
  d.pull_N = r.quantity("pull", dim::force, 0.0, Rule::non_negative());
  d.f0_N = r.quantity("f0", dim::force, 0.0, Rule::non_negative());
  d.f1_N_s_per_m = r.quantity("f1", Dimension{1, 0, -1, 0}, 0.0, Rule::non_negative());
  d.f2_N_s2_per_m2 = r.quantity("f2", Dimension{1, -1, 0, 0}, 0.0, Rule::non_negative());
  d.texture_factor = r.quantity("texture_factor", dim::none, 1.0, Rule::positive());
  d.a_N_per_m2 = r.quantity("a", dim::pressure, 0.0, Rule::non_negative());
  d.b_N_s_per_m3 = r.quantity("b", Dimension{1, -2, -1, 0}, 0.0, Rule::non_negative());
  d.c_N_s2_per_m4 = r.quantity("c", Dimension{1, -3, 0, 0}, 0.0, Rule::non_negative());
  d.width_m = r.quantity("width", dim::length, 0.0, Rule::non_negative());
  d.depth_m = r.quantity("depth", dim::length, 0.0, Rule::non_negative());
  r.finish();
}

void read_course(MapReader r, CourseSpec& c) {
  const std::string kind = r.choice("kind", {"none", "iso3888-1", "cones", "circle"}, "none");
  c.kind = kind == "iso3888-1" ? CourseSpec::Kind::iso3888_1
           : kind == "cones"   ? CourseSpec::Kind::cones
           : kind == "circle"  ? CourseSpec::Kind::circle
                               : CourseSpec::Kind::none;
  const std::vector<double> start = r.row("start", {dim::length, dim::length});
  if (!start.empty()) {
    c.start_x_m = start[0];
    c.start_y_m = start[1];
  }
  c.vehicle_width_m = r.quantity("vehicle_width", dim::length, c.vehicle_width_m, Rule::positive());
  c.offset_m = r.quantity("offset", dim::length, c.offset_m, Rule::any());
  c.radius_m = r.quantity("radius", dim::length, c.radius_m, Rule::any());
  if (c.kind == CourseSpec::Kind::circle && std::abs(c.radius_m) < 5.0)
    r.fail("radius", format_for_humans(c.radius_m, dim::length), "|radius| must be at least 5 m");
  c.laps = r.integer("laps", c.laps, 1, 100);
  for (const Eigen::Vector2d& p : read_points(r, "cones")) c.cones.push_back({p});
  c.centreline = read_points(r, "centreline");
  r.finish();
  if (c.kind == CourseSpec::Kind::iso3888_1) build_iso3888_1(c);
  if (c.kind == CourseSpec::Kind::circle) build_circle(c);
}

void read_stop(MapReader r, StopSpec& s) {
  MapReader stall = r.section("stall");
  s.stall = stall.boolean("enabled", r.has("stall"));
  s.stall_speed_mps = stall.quantity("speed_below", dim::speed, s.stall_speed_mps, Rule::positive());
  s.stall_slip = stall.quantity("slip_above", dim::none, s.stall_slip, Rule::between(0.0, 1.0, false, false));
  s.stall_hold_s = stall.quantity("hold", dim::time, s.stall_hold_s, Rule::non_negative());
  s.stop_on_stall = stall.boolean("stop", true);
  stall.finish();
  s.rollover_roll_rad = r.quantity("rollover_roll", dim::angle, s.rollover_roll_rad, Rule::between(0.0, 90.0 * kDeg, false, true));
  s.off_course = r.has("off_course");
  s.off_course_m = r.quantity("off_course", dim::length, s.off_course_m, Rule::positive());
  s.stop_on_cone_hit = r.choice("cone_hit", {"continue", "stop"}, "continue") == "stop";
  r.finish();
}

void read_video(MapReader r, VideoSpec& v) {
  v.fps = r.integer("fps", v.fps, 1, 240);
  const std::string size = r.text("size", "1280x720");
  if (!parse_frame_size(size, v.width, v.height)) r.fail("size", size, "must be WIDTHxHEIGHT, each in [16, 7680]");
  render::parse_camera_mode(r.choice("camera", {"chase", "side", "top", "fixed"}, "chase"), v.camera);
  v.force_arrows = r.boolean("force_arrows", false);
  const std::string aa = r.choice("antialiasing", {"edge-filter", "multisample", "none"}, "edge-filter");
  v.antialiasing = aa == "multisample" ? render::Antialiasing::multisample
                   : aa == "none"      ? render::Antialiasing::none
                                       : render::Antialiasing::edge_filter;
  v.samples = r.integer("samples", v.samples, 2, 8);
  r.finish();
}

}  // namespace

bool parse_frame_size(std::string_view text, int& width, int& height) {
  const auto x = text.find('x');
  if (x == std::string_view::npos) return false;
  try {
    std::size_t used = 0;
    const std::string w(text.substr(0, x)), h(text.substr(x + 1));
    width = std::stoi(w, &used);
    if (used != w.size()) return false;
    height = std::stoi(h, &used);
    if (used != h.size()) return false;
  } catch (const std::exception&) {
    return false;
  }
  return width >= 16 && width <= 7680 && height >= 16 && height <= 4320 && width % 2 == 0 && height % 2 == 0;
}

Scenario read_scenario(MapReader& r, const std::string& folder) {
  Scenario s;
  s.name = r.required_text("name");
  if (!is_file_name(s.name)) r.fail("name", s.name, std::string(kFileNameRule) + " (it names the output folder)");
  s.description = r.text("description", "");
  s.tractor = r.text("tractor", s.tractor);
  s.tractor_origin = {r.where("tractor"), "tractor"};
  r.section("tractor_set");  // its keys go to the tractor file (load_scenario), checked there
  read_terrain(r.section("terrain"), s.terrain, folder);

  MapReader init = r.section("initial");
  s.initial.x_m = init.quantity("x", dim::length, 0.0, Rule::any());
  s.initial.y_m = init.quantity("y", dim::length, 0.0, Rule::any());
  s.initial.heading_rad = init.quantity("heading", dim::angle, 0.0, Rule::any());
  s.initial.speed_mps = init.quantity("speed", dim::speed, 0.0, Rule::between(0.0, 20.0));
  init.finish();

  s.duration_s = r.required_quantity("duration", dim::time, Rule::between(0.0, 3600.0, false, true));
  s.time_step_s = r.quantity("time_step", dim::time, s.time_step_s, Rule::between(1e-5, 0.01));
  s.output_rate_hz = r.quantity("output_rate", kPerSecond, s.output_rate_hz, Rule::between(0.1, 10000.0));
  if (s.output_rate_hz * s.time_step_s > 1.0 + 1e-9)
    r.fail("output_rate", format_for_humans(s.output_rate_hz, kPerSecond), "must not exceed one row a time step");

  MapReader in = r.section("inputs");
  s.inputs.steer_rad = read_timeline(in, "steer", dim::angle, Rule::between(-45.0 * kDeg, 45.0 * kDeg));
  s.inputs.throttle = read_timeline(in, "throttle", dim::none, Rule::between(0.0, 1.0));
  s.inputs.gear = read_timeline(in, "gear", dim::none, Rule::between(-2.0, 8.0));
  s.inputs.brake_left = read_timeline(in, "brake_left", dim::none, Rule::between(0.0, 1.0));
  s.inputs.brake_right = read_timeline(in, "brake_right", dim::none, Rule::between(0.0, 1.0));
  s.inputs.service_brake = read_timeline(in, "service_brake", dim::none, Rule::between(0.0, 1.0));
  s.inputs.parking_brake = read_timeline(in, "parking_brake", dim::none, Rule::between(0.0, 1.0));
  s.inputs.diff_lock = read_timeline(in, "diff_lock", dim::none, Rule::between(0.0, 1.0));
  s.inputs.drawbar_pull_N = read_timeline(in, "drawbar_pull", dim::force, Rule::non_negative());
  s.inputs.front_drive = read_timeline(in, "front_drive", dim::none, Rule::between(0.0, 1.0));
  in.finish();

  MapReader drivers = r.section("drivers");
  if (drivers.has("speed")) {
    MapReader sp = drivers.section("speed");
    s.speed_driver.enabled = true;
    s.speed_driver.target_mps = read_timeline(sp, "target", dim::speed, Rule::between(0.0, 20.0));
    if (s.speed_driver.target_mps.empty()) sp.fail("target", "(missing)", "required key, a speed");
    s.speed_driver.proportional_per_mps = sp.quantity("proportional", kSecondPerMetre, 0.4, Rule::non_negative());
    s.speed_driver.integral_per_m = sp.quantity("integral", dim::per_length, 0.15, Rule::non_negative());
    sp.finish();
  } else {
    drivers.section("speed").finish();
  }
  if (drivers.has("path")) {
    MapReader pa = drivers.section("path");
    s.path_driver.enabled = true;
    s.path_driver.preview_m = pa.quantity("preview", dim::length, 6.0, Rule::positive());
    s.path_driver.stanley = pa.choice("law", {"pure-pursuit", "stanley"}, "pure-pursuit") == "stanley";
    s.path_driver.stanley_gain = pa.quantity("gain", kPerSecond, 1.5, Rule::positive());
    s.path_driver.waypoints = read_points(pa, "waypoints");
    pa.finish();
  } else {
    drivers.section("path").finish();
  }
  drivers.finish();

  read_drawbar(r.section("drawbar"), s.drawbar);
  read_course(r.section("course"), s.course);
  if (s.path_driver.enabled && s.path_driver.waypoints.empty()) s.path_driver.waypoints = s.course.centreline;
  if (s.path_driver.enabled && s.path_driver.waypoints.size() < 2)
    r.fail("drivers", "path", "the path driver needs waypoints, or a course with a centreline");
  for (std::size_t i = 1; i < s.path_driver.waypoints.size(); ++i)
    if ((s.path_driver.waypoints[i] - s.path_driver.waypoints[i - 1]).norm() == 0.0)
      r.fail("drivers", "path", "waypoints must be distinct from their neighbours");
  read_stop(r.section("stop"), s.stop);
  read_video(r.section("video"), s.video);
  r.finish();
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  YAML::Node root = load_yaml_file(path);
  if (!root.IsMap()) throw InputError(path + ":1:1", "expected a mapping of keys at the top level");
  // --set tractor.KEY goes to the tractor file; everything else overrides this file.
  std::vector<Override> own, tractor;
  for (const Override& o : overrides) (o.path.rfind("tractor.", 0) == 0 ? tractor : own).push_back(o);
  for (Override& o : tractor) o.path = o.path.substr(8);
  apply_overrides(root, own);
  MapReader r(root, path, "", "");
  if (!r.has("kind")) r.fail("kind", "(missing)", "required key: scenario");
  r.choice("kind", {"scenario"}, "scenario");
  // tractor_set: dotted keys of the tractor file set by the scenario (before the command line's).
  std::vector<Override> from_file;
  if (r.is_mapping("tractor_set")) {
    const YAML::Node& const_root = root;
    for (const auto& kv : const_root["tractor_set"]) {
      const YAML::Mark m = kv.second.Mark();
      from_file.push_back({kv.first.Scalar(), kv.second.Scalar(),
                           path + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1)});
    }
  }
  Scenario s = read_scenario(r, std::filesystem::path(path).parent_path().string());
  s.tractor_overrides = from_file;
  s.tractor_overrides.insert(s.tractor_overrides.end(), tractor.begin(), tractor.end());
  // Front drive engaged on a tractor that has none: caught here, where the input's place is known.
  double engaged_at = 0.0;
  if (s.inputs.front_drive.exceeds(0.5, &engaged_at)) {
    vehicle::TractorSpec spec;
    try {
      spec = load_tractor(s.tractor, s.tractor_overrides, &s.tractor_origin);
    } catch (const InputError& e) {
      throw at_override_origin(e, s.tractor_overrides, "tractor", "tractor_set");
    }
    if (!spec.driveline.front_drive_available) {
      MapReader in = r.section("inputs");
      const std::string value = in.is_mapping("front_drive")
                                    ? "(a timeline, on at " + format_for_humans(engaged_at, dim::time) + ")"
                                    : in.text("front_drive", "");
      in.fail("front_drive", value,
              "the tractor '" + spec.name +
                  "' has no front drive (driveline.front_drive_available: false); choose one that has, e.g. "
                  "tractor: default-mfwd");
    }
  }
  return s;
}

}  // namespace offroad::scenarios
