#include "scenarios/spec/scenario_file.h"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "scenarios/spec/course.h"
#include "scenarios/spec/field_reader.h"
#include "scenarios/spec/scenario_fields.h"
#include "scenarios/io/output_file.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/spec/tractor_file.h"
#include "sim/terrain.h"

namespace offroad::scenarios {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Dimension kPerSecond{0, 0, -1, 0};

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

// One field of kScenarioFields (its key, default and rule are the list's), from the reader of its
// section.
void read_listed(MapReader& r, std::string_view dotted, Scenario& s) { read_listed_field(r, kScenarioFields, dotted, s); }

std::vector<Eigen::Vector2d> read_points(MapReader& r, std::string_view key) {
  std::vector<Eigen::Vector2d> pts;
  for (const auto& row : r.rows(key, {dim::length, dim::length})) pts.push_back({row[0], row[1]});
  return pts;
}

void read_terrain(MapReader r, Scenario& s, const std::string& folder) {
  TerrainSpec& t = s.terrain;
  read_listed(r, "terrain.shape", s);
  read_listed(r, "terrain.slope", s);
  read_listed(r, "terrain.uphill_azimuth", s);
  for (const char* key : {"terrain.tilt_rate", "terrain.tilt_hold", "terrain.tilt_max"}) read_listed(r, key, s);
  if (t.shape == TerrainSpec::Shape::heightfield) {
    read_listed(r, "terrain.file", s);
    const std::string file = t.heightfield_file;
    if (!t.heightfield_file.empty() && t.heightfield_file.front() != '/')
      t.heightfield_file = (std::filesystem::path(folder) / t.heightfield_file).string();
    try {
      sim::check_heightfield_file(t.heightfield_file);  // its size, from the PNG header, before any decoding
    } catch (const std::runtime_error& e) {
      r.fail("file", file, e.what());
    }
    read_listed(r, "terrain.spacing", s);
    read_listed(r, "terrain.z_min", s);
    read_listed(r, "terrain.z_max", s);
  } else {
    // The heightfield's keys are known on the other shapes too, and unused there.
    for (const char* key : {"file", "spacing", "z_min", "z_max"}) r.text(key, "");
  }
  read_listed(r, "terrain.soil", s);
  read_listed(r, "terrain.memory", s);
  read_listed(r, "terrain.cell_size", s);
  t.soil_origin = {r.where("soil"), r.key_name("soil")};
  t.memory_origin = {r.where("memory"), r.key_name("memory")};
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

void read_drawbar(MapReader r, Scenario& s) {
  for (const char* key : {"kind", "pull", "f0", "f1", "f2", "texture_factor", "a", "b", "c", "width", "depth"})
    read_listed(r, std::string("drawbar.") + key, s);
  r.finish();
}

void read_course(MapReader r, Scenario& s) {
  CourseSpec& c = s.course;
  read_listed(r, "course.kind", s);
  const std::vector<double> start = r.row("start", {dim::length, dim::length});
  if (!start.empty()) {
    c.start_x_m = start[0];
    c.start_y_m = start[1];
  }
  read_listed(r, "course.vehicle_width", s);
  read_listed(r, "course.offset", s);
  read_listed(r, "course.radius", s);
  if (c.kind == CourseSpec::Kind::circle && std::abs(c.radius_m) < 5.0)
    r.fail("radius", format_for_humans(c.radius_m, dim::length), "|radius| must be at least 5 m");
  read_listed(r, "course.laps", s);
  for (const Eigen::Vector2d& p : read_points(r, "cones")) c.cones.push_back({p});
  c.centreline = read_points(r, "centreline");
  r.finish();
  if (c.kind == CourseSpec::Kind::iso3888_1) build_iso3888_1(c);
  if (c.kind == CourseSpec::Kind::circle) build_circle(c);
}

void read_stop(MapReader r, Scenario& s) {
  MapReader st = r.section("stall");
  s.stop.stall = r.has("stall");  // the section given turns the rule on unless it says enabled: false
  for (const char* key : {"enabled", "speed_below", "slip_above", "hold", "stop"}) read_listed(st, std::string("stop.stall.") + key, s);
  st.finish();
  read_listed(r, "stop.rollover_roll", s);
  read_listed(r, "stop.rollover_to_ground_contact", s);
  s.stop.off_course = r.has("off_course");
  read_listed(r, "stop.off_course", s);
  read_listed(r, "stop.cone_hit", s);
  r.finish();
}

void read_video(MapReader r, Scenario& s) {
  read_listed(r, "video.fps", s);
  const std::string size = r.text("size", "1280x720");
  if (!parse_frame_size(size, s.video.width, s.video.height)) r.fail("size", size, "must be WIDTHxHEIGHT, each in [16, 7680]");
  for (const char* key : {"camera", "force_arrows", "antialiasing", "samples"}) read_listed(r, std::string("video.") + key, s);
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
  read_listed(r, "name", s);
  if (!is_file_name(s.name)) r.fail("name", s.name, std::string(kFileNameRule) + " (it names the output folder)");
  read_listed(r, "description", s);
  read_listed(r, "tractor", s);
  s.tractor_origin = {r.where("tractor"), "tractor"};
  r.section("tractor_set");  // its keys go to the tractor file (load_scenario), checked there
  read_listed(r, "trailer", s);
  s.trailer_origin = {r.where("trailer"), "trailer"};
  r.section("trailer_set");  // its keys go to the trailer file, likewise
  if (s.trailer.empty() && r.has("trailer_set")) r.fail("trailer_set", "(a mapping)", "needs a trailer: the scenario names none");
  read_terrain(r.section("terrain"), s, folder);

  MapReader init = r.section("initial");
  for (const char* key : {"x", "y", "heading", "speed"}) read_listed(init, std::string("initial.") + key, s);
  init.finish();

  for (const char* key : {"duration", "time_step", "output_rate"}) read_listed(r, key, s);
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
  s.inputs.trailer_brake = read_timeline(in, "trailer_brake", dim::none, Rule::between(0.0, 1.0));
  if (s.trailer.empty() && !s.inputs.trailer_brake.empty())
    in.fail("trailer_brake", "(a brake input)", "needs a trailer: the scenario names none");
  s.inputs.lift_m = read_timeline(in, "lift", dim::length, Rule::non_negative());
  s.inputs.front_lift_m = read_timeline(in, "front_lift", dim::length, Rule::non_negative());
  in.finish();

  MapReader drivers = r.section("drivers");
  if (drivers.has("speed")) {
    MapReader sp = drivers.section("speed");
    s.speed_driver.enabled = true;
    s.speed_driver.target_mps = read_timeline(sp, "target", dim::speed, Rule::between(0.0, 20.0));
    if (s.speed_driver.target_mps.empty()) sp.fail("target", "(missing)", "required key, a speed");
    read_listed(sp, "drivers.speed.proportional", s);
    read_listed(sp, "drivers.speed.integral", s);
    sp.finish();
  } else {
    drivers.section("speed").finish();
  }
  if (drivers.has("path")) {
    MapReader pa = drivers.section("path");
    s.path_driver.enabled = true;
    for (const char* key : {"preview", "law", "gain"}) read_listed(pa, std::string("drivers.path.") + key, s);
    s.path_driver.waypoints = read_points(pa, "waypoints");
    pa.finish();
  } else {
    drivers.section("path").finish();
  }
  drivers.finish();

  read_drawbar(r.section("drawbar"), s);
  read_listed(r, "implement", s);
  s.implements.rear_origin = {r.where("implement"), "implement"};
  read_listed(r, "front_implement", s);
  s.implements.front_origin = {r.where("front_implement"), "front_implement"};
  {
    MapReader dc = r.section("draft_control");
    read_listed(dc, "draft_control.set_draft", s);
    read_listed(dc, "draft_control.band", s);
    dc.finish();
    s.implements.draft_control.enabled = s.implements.draft_control.set_draft_N > 0.0;
    if (s.implements.draft_control.enabled && s.implements.rear.empty())
      dc.fail("set_draft", format_for_humans(s.implements.draft_control.set_draft_N, dim::force),
              "draft control needs a rear implement (the scenario's implement key)");
  }
  read_course(r.section("course"), s);
  if (s.path_driver.enabled && s.path_driver.waypoints.empty()) s.path_driver.waypoints = s.course.centreline;
  if (s.path_driver.enabled && s.path_driver.waypoints.size() < 2)
    r.fail("drivers", "path", "the path driver needs waypoints, or a course with a centreline");
  for (std::size_t i = 1; i < s.path_driver.waypoints.size(); ++i)
    if ((s.path_driver.waypoints[i] - s.path_driver.waypoints[i - 1]).norm() == 0.0)
      r.fail("drivers", "path", "waypoints must be distinct from their neighbours");
  read_stop(r.section("stop"), s);
  read_video(r.section("video"), s);
  r.finish();
  return s;
}

ScenarioOverrides split_scenario_overrides(const std::vector<Override>& overrides) {
  ScenarioOverrides split;
  for (const Override& o : overrides) {
    if (o.path.rfind("tractor.", 0) == 0) split.tractor.push_back(o);
    else if (o.path.rfind("trailer.", 0) == 0) split.trailer.push_back(o);
    else split.own.push_back(o);
  }
  for (Override& o : split.tractor) o.path = o.path.substr(8);
  for (Override& o : split.trailer) o.path = o.path.substr(8);
  return split;
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  YAML::Node root = load_yaml_file(path);
  if (!root.IsMap()) throw InputError(path + ":1:1", "expected a mapping of keys at the top level");
  const auto [own, tractor, trailer] = split_scenario_overrides(overrides);
  apply_overrides(root, own);
  MapReader r(root, path, "", "");
  if (!r.has("kind")) r.fail("kind", "(missing)", "required key: scenario");
  r.choice("kind", {"scenario"}, "scenario");
  // tractor_set, trailer_set: dotted keys of the tractor (trailer) file set by the scenario (before
  // the command line's).
  auto set_section = [&](const char* section) {
    std::vector<Override> from_file;
    if (r.is_mapping(section)) {
      const YAML::Node& const_root = root;
      for (const auto& kv : const_root[section]) {
        const YAML::Mark m = kv.second.Mark();
        from_file.push_back({kv.first.Scalar(), kv.second.Scalar(),
                             path + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1)});
      }
    }
    return from_file;
  };
  const std::vector<Override> tractor_from_file = set_section("tractor_set");
  const std::vector<Override> trailer_from_file = set_section("trailer_set");
  Scenario s = read_scenario(r, std::filesystem::path(path).parent_path().string());
  s.tractor_overrides = tractor_from_file;
  s.tractor_overrides.insert(s.tractor_overrides.end(), tractor.begin(), tractor.end());
  s.trailer_overrides = trailer_from_file;
  s.trailer_overrides.insert(s.trailer_overrides.end(), trailer.begin(), trailer.end());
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
