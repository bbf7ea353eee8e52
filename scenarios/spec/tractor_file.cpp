#include "scenarios/spec/tractor_file.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "scenarios/spec/parameter_files.h"

namespace offroad::scenarios {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr Dimension kInertia{1, 2, 0, 0};        // kg m^2
constexpr Dimension kTorque{1, 2, -2, 0};        // N m
constexpr Dimension kAngularSpeed{0, 0, -1, 1};  // rad/s, rpm, deg/s
constexpr Dimension kDamping{1, 0, -1, 0};       // N s/m

// A comma-separated list of positive numbers in one value ("16, 10.5, 7.3").
std::vector<double> positive_list(MapReader& r, std::string_view key, const std::vector<double>& fallback) {
  if (!r.has(key)) {
    r.text(key, "");  // marks the key as read
    return fallback;
  }
  const std::string text = r.required_text(key);
  std::vector<double> out;
  std::stringstream cells(text);
  std::string cell;
  while (std::getline(cells, cell, ',')) {
    double v = 0.0;
    try {
      v = parse_si(cell, dim::none);
    } catch (const UnitError& e) {
      r.fail(key, text, e.what());
    }
    if (!(v > 0.0)) r.fail(key, text, "every ratio must be > 0");
    out.push_back(v);
  }
  return out;
}

vehicle::TyreMapMode read_map_mode(MapReader& r) {
  const std::string m = r.choice("tyre_map", {"auto", "on", "off"}, "auto");
  if (m == "on") return vehicle::TyreMapMode::on;
  if (m == "off") return vehicle::TyreMapMode::off;
  return vehicle::TyreMapMode::automatic;
}

void read_axle(MapReader r, vehicle::AxleSpec& a) {
  a.tyre = r.text("tyre", a.tyre);
  a.tyre_model = r.text("tyre_model", a.tyre_model);
  a.tyre_map = read_map_mode(r);
  a.track_m = r.quantity("track", dim::length, a.track_m, Rule::positive());
  a.wheel_inertia_kg_m2 = r.quantity("wheel_inertia", kInertia, a.wheel_inertia_kg_m2, Rule::positive());
  a.tyre_vertical_damping_ratio =
      r.quantity("tyre_vertical_damping_ratio", dim::none, a.tyre_vertical_damping_ratio, Rule::between(0.0, 2.0));
  r.finish();
}

}  // namespace

vehicle::TractorSpec read_tractor(MapReader& r) {
  vehicle::TractorSpec t;
  t.name = r.required_text("name");
  r.text("description", "");
  r.text("source", "");
  t.mass_kg = r.quantity("mass", dim::mass, t.mass_kg, Rule::positive());
  t.wheelbase_m = r.quantity("wheelbase", dim::length, t.wheelbase_m, Rule::positive());
  t.cg_ahead_of_rear_axle_m = r.quantity("cg_ahead_of_rear_axle", dim::length, t.cg_ahead_of_rear_axle_m,
                                         Rule::between(0.0, t.wheelbase_m, false, false));
  t.cg_height_m = r.quantity("cg_height", dim::length, t.cg_height_m, Rule::positive());
  t.roll_inertia_kg_m2 = r.quantity("roll_inertia", kInertia, t.roll_inertia_kg_m2, Rule::positive());
  t.pitch_inertia_kg_m2 = r.quantity("pitch_inertia", kInertia, t.pitch_inertia_kg_m2, Rule::positive());
  t.yaw_inertia_kg_m2 = r.quantity("yaw_inertia", kInertia, t.yaw_inertia_kg_m2, Rule::positive());
  read_axle(r.section("front"), t.front);
  read_axle(r.section("rear"), t.rear);

  {
    MapReader a = r.section("front_axle");
    vehicle::FrontAxleSpec& f = t.front_axle;
    f.pivot_height_m = a.quantity("pivot_height", dim::length, f.pivot_height_m, Rule::between(0.0, t.cg_height_m, false, false));
    f.oscillation_stop_rad =
        a.quantity("oscillation_stop", dim::angle, f.oscillation_stop_rad, Rule::between(0.0, 45.0 * kDeg, false, false));
    f.mass_kg = a.quantity("mass", dim::mass, f.mass_kg, Rule::between(0.0, t.mass_kg, false, false));
    f.roll_inertia_kg_m2 = a.quantity("roll_inertia", kInertia, f.roll_inertia_kg_m2, Rule::positive());
    f.pitch_inertia_kg_m2 = a.quantity("pitch_inertia", kInertia, f.pitch_inertia_kg_m2, Rule::positive());
    f.yaw_inertia_kg_m2 = a.quantity("yaw_inertia", kInertia, f.yaw_inertia_kg_m2, Rule::positive());
    a.finish();
  }
  {
    MapReader d = r.section("driveline");
    vehicle::DrivelineSpec& s = t.driveline;
    {
      MapReader e = d.section("engine");
      vehicle::EngineSpec& g = s.engine;
      g.rated_speed_radps = e.quantity("rated_speed", kAngularSpeed, g.rated_speed_radps, Rule::positive());
      g.rated_torque_Nm = e.quantity("rated_torque", kTorque, g.rated_torque_Nm, Rule::positive());
      g.torque_backup = e.quantity("torque_backup", dim::none, g.torque_backup, Rule::between(0.0, 1.0));
      g.peak_torque_speed_radps = e.quantity("peak_torque_speed", kAngularSpeed, g.peak_torque_speed_radps,
                                             Rule::between(0.0, g.rated_speed_radps, false, false));
      g.idle_speed_radps = e.quantity("idle_speed", kAngularSpeed, g.idle_speed_radps, Rule::positive());
      g.governor_droop = e.quantity("governor_droop", dim::none, g.governor_droop, Rule::between(0.0, 0.5, false, true));
      g.friction_torque_Nm = e.quantity("friction_torque", kTorque, g.friction_torque_Nm, Rule::non_negative());
      g.inertia_kg_m2 = e.quantity("inertia", kInertia, g.inertia_kg_m2, Rule::positive());
      g.clutch_slip_speed_radps = e.quantity("clutch_slip_speed", kAngularSpeed, g.clutch_slip_speed_radps,
                                             Rule::between(0.0, g.rated_speed_radps, true, false));
      e.finish();
    }
    s.forward_ratios = positive_list(d, "forward_ratios", s.forward_ratios);
    s.reverse_ratios = positive_list(d, "reverse_ratios", s.reverse_ratios);
    if (s.forward_ratios.empty()) d.fail("forward_ratios", "", "at least one forward gear is needed");
    s.final_drive_ratio = d.quantity("final_drive_ratio", dim::none, s.final_drive_ratio, Rule::positive());
    s.efficiency = d.quantity("efficiency", dim::none, s.efficiency, Rule::between(0.0, 1.0, false, true));
    s.front_drive_available = d.boolean("front_drive_available", s.front_drive_available);
    s.front_lead = d.quantity("front_lead", dim::none, s.front_lead, Rule::between(0.9, 1.2));
    {
      MapReader b = d.section("brakes");
      vehicle::BrakeSpec& k = s.brakes;
      k.rear_brake_torque_max_Nm = b.quantity("rear_brake_torque_max", kTorque, k.rear_brake_torque_max_Nm, Rule::non_negative());
      k.parking_brake_torque_Nm = b.quantity("parking_brake_torque", kTorque, k.parking_brake_torque_Nm, Rule::non_negative());
      k.lock_speed_radps = b.quantity("lock_speed", kAngularSpeed, k.lock_speed_radps, Rule::between(1e-9, 1.0));
      b.finish();
    }
    d.finish();
  }
  {
    MapReader s = r.section("steering");
    t.steering.max_angle_rad =
        s.quantity("max_angle", dim::angle, t.steering.max_angle_rad, Rule::between(0.0, 80.0 * kDeg, false, false));
    t.steering.max_rate_radps = s.quantity("max_rate", kAngularSpeed, t.steering.max_rate_radps, Rule::positive());
    s.finish();
  }
  {
    MapReader h = r.section("hitch");
    t.hitch_x_m = h.quantity("x", dim::length, t.hitch_x_m, Rule::any());
    t.hitch_height_m = h.quantity("height", dim::length, t.hitch_height_m, Rule::non_negative());
    h.finish();
  }
  {
    MapReader l = r.section("low_speed");
    vehicle::LowSpeedSpec& s = t.low_speed;
    s.deflection_damping_ratio = l.quantity("deflection_damping_ratio", dim::none, s.deflection_damping_ratio, Rule::non_negative());
    s.deflection_damping_fade_speed_mps =
        l.quantity("deflection_damping_fade_speed", dim::speed, s.deflection_damping_fade_speed_mps, Rule::positive());
    s.rolling_resistance_hold_speed_mps =
        l.quantity("rolling_resistance_hold_speed", dim::speed, s.rolling_resistance_hold_speed_mps, Rule::positive());
    l.finish();
  }
  r.finish();
  return t;
}

namespace {

// The tractor document with the overrides applied, and the reader over it.
struct TractorDocument {
  std::string path;
  YAML::Node root;
};

TractorDocument open_tractor(std::string_view name_or_path, const std::vector<Override>& overrides, const Origin* origin) {
  TractorDocument d;
  d.path = resolve_parameter_file(name_or_path, "tractor", origin);
  d.root = load_yaml_file(d.path);
  if (!d.root.IsMap()) throw InputError(d.path + ":1:1", "expected a mapping of keys at the top level");
  apply_overrides(d.root, overrides);
  return d;
}

vehicle::TractorSpec read_tractor_document(const TractorDocument& d) {
  MapReader r(d.root, d.path, "", "tractor");
  if (!r.has("kind")) r.fail("kind", "(missing)", "required key, must be tractor");
  const std::string kind = r.required_text("kind");
  if (kind != "tractor") r.fail("kind", kind, "must be tractor here");
  return read_tractor(r);
}

}  // namespace

vehicle::TractorSpec load_tractor(std::string_view name_or_path, const std::vector<Override>& overrides,
                                  const Origin* origin) {
  return read_tractor_document(open_tractor(name_or_path, overrides, origin));
}

TractorWithTyres load_tractor_with_tyres(std::string_view name_or_path, const std::vector<Override>& overrides,
                                         const Origin* origin) {
  const TractorDocument d = open_tractor(name_or_path, overrides, origin);
  TractorWithTyres out;
  out.tractor = read_tractor_document(d);
  // A tyre named by a relative path is looked up next to the tractor file first; an unknown one is
  // reported at its key in the tractor file.
  auto tyre_of = [&](const std::string& name, const char* axle) {
    MapReader section = MapReader(d.root, d.path, "", "tractor").section(axle);
    const Origin at{section.where("tyre"), std::string(axle) + ".tyre"};
    const bool is_path = name.find('/') != std::string::npos;
    if (is_path && !std::filesystem::path(name).is_absolute()) {
      const std::filesystem::path beside = std::filesystem::path(d.path).parent_path() / name;
      if (std::filesystem::exists(beside)) return load_tyre(beside.string(), {}, &at);
    }
    return load_tyre(name, {}, &at);
  };
  out.front_tyre = tyre_of(out.tractor.front.tyre, "front");
  out.rear_tyre = tyre_of(out.tractor.rear.tyre, "rear");
  return out;
}

}  // namespace offroad::scenarios
