// The fields of a tractor file (kind: tractor) and of vehicle::TractorSpec, described once
// (tyre/field.h): the loader reads them, the Tractor's constructor checks a spec with the same
// rules, and the docs' key table is made from them. Rules written here and nowhere else. Every key
// is optional but the name: a file that leaves one out gets TractorSpec's default.
#pragma once

#include <algorithm>
#include <array>
#include <span>
#include <string_view>

#include "tyre/field.h"
#include "tyre/model_registry.h"
#include "vehicle/tractor_spec.h"

namespace offroad::vehicle {

namespace tractor_spec_fields {

using tyre::Choice;
using tyre::Field;
using tyre::Range;
namespace dim = tyre::dim;

inline constexpr Choice kMapModes[] = {{"auto", static_cast<int>(TyreMapMode::automatic)},
                                       {"on", static_cast<int>(TyreMapMode::on)},
                                       {"off", static_cast<int>(TyreMapMode::off)}};
constexpr std::span<const Choice> map_modes() { return kMapModes; }
inline constexpr Choice kWheelBallastKinds[] = {{"cast", static_cast<int>(WheelBallastKind::cast)},
                                                {"liquid", static_cast<int>(WheelBallastKind::liquid)}};
constexpr std::span<const Choice> wheel_ballast_kinds() { return kWheelBallastKinds; }

// The registered tyre models by their names, then "" (the default model); a choice's value is the
// model's index in tyre::registered_models(), -1 for "".
std::span<const Choice> tyre_models();
int tyre_model_index(const tyre::ModelInfo* model);
const tyre::ModelInfo* tyre_model_at(int index);

// The axle's tyre model, held as the registry's entry (nullptr: the default), read as a choice.
template <AxleSpec TractorSpec::*axle>
constexpr tyre::Access<TractorSpec> tyre_model_access() {
  tyre::Access<TractorSpec> a;
  a.type = tyre::FieldType::choice;
  a.number = [](const TractorSpec& s) { return static_cast<double>(tyre_model_index((s.*axle).tyre_model)); };
  a.set_number = [](TractorSpec& s, double v) { (s.*axle).tyre_model = tyre_model_at(static_cast<int>(v)); };
  return a;
}

// One axle's keys, for the front and the rear alike.
template <AxleSpec TractorSpec::*axle>
constexpr std::array<Field<TractorSpec>, 6> axle_fields(std::string_view section) {
  using A = AxleSpec;
  return {{
      {.section = section, .key = "tyre", .at = tyre::text<axle, &A::tyre>(),
       .meaning = "tyre file name (scenarios/tyres) or path; a relative path is looked for beside the tractor file first"},
      {.section = section, .key = "tyre_model", .at = tyre_model_access<axle>(), .choices = tyre_models,
       .meaning = "tyre model (offroad list models); \"\" = the project's default model, spoke (tyre/model_registry.h)"},
      {.section = section, .key = "tyre_map", .at = tyre::choice<axle, &A::tyre_map>(), .choices = map_modes,
       .meaning = "tabulate the model once and interpolate each step: auto = for the slow models"},
      {.section = section, .key = "track", .at = tyre::quantity<axle, &A::track_m>(), .dimension = dim::length,
       .range = Range::positive(), .meaning = "wheel centre to wheel centre"},
      {.section = section, .key = "wheel_inertia", .at = tyre::quantity<axle, &A::wheel_inertia_kg_m2>(),
       .dimension = dim::inertia, .range = Range::positive(), .meaning = "spin inertia of one wheel and tyre"},
      {.section = section, .key = "tyre_vertical_damping_ratio", .at = tyre::quantity<axle, &A::tyre_vertical_damping_ratio>(),
       .dimension = dim::none, .range = Range::between(0.0, 2.0),
       .meaning = "damping of the wheel's vertical load, of critical for its static load"},
  }};
}

// One linkage's keys, for the three-point hitch and the front linkage alike.
template <LinkageSpec TractorSpec::*linkage>
constexpr std::array<Field<TractorSpec>, 4> linkage_fields(std::string_view section, std::string_view where) {
  using K = LinkageSpec;
  return {{
      {.section = section, .key = "x", .at = tyre::quantity<linkage, &K::x_m>(), .dimension = dim::length,
       .meaning = where},
      {.section = section, .key = "height", .at = tyre::quantity<linkage, &K::height_m>(), .dimension = dim::length,
       .range = Range::non_negative(), .meaning = "the lower-link points above the ground in the working position (lift 0)"},
      {.section = section, .key = "lift_range", .at = tyre::quantity<linkage, &K::lift_range_m>(), .dimension = dim::length,
       .range = Range::positive(), .meaning = "the highest lift above the working position"},
      {.section = section, .key = "lift_rate", .at = tyre::quantity<linkage, &K::lift_rate_mps>(), .dimension = dim::speed,
       .range = Range::positive(), .meaning = "the hydraulics' lifting and lowering speed"},
  }};
}

using tyre::joined;

inline constexpr double kDeg = 0.017453292519943295;
// The upper end of a range given by another field (Field::upper_bound): a placeholder, never used.
inline constexpr double kFromField = 0.0;

using S = TractorSpec;
using F = FrontAxleSpec;
using D = DrivelineSpec;
using G = EngineSpec;
using B = BrakeSpec;
using W = SteeringSpec;
using L = LowSpeedSpec;
using Q = BallastSpec;

inline constexpr auto kBody = std::to_array<Field<TractorSpec>>({
    {.key = "name", .at = tyre::text<&S::name>(), .absent = tyre::required, .meaning = "the tractor's name (its file's name)"},
    {.key = "description", .at = tyre::unkept_text<S>(), .meaning = "free text"},
    {.key = "source", .at = tyre::unkept_text<S>(), .meaning = "free text: where the figures come from"},
    {.key = "mass", .at = tyre::quantity<&S::mass_kg>(), .dimension = dim::mass, .range = Range::positive(),
     .meaning = "operating mass, everything included"},
    {.key = "wheelbase", .at = tyre::quantity<&S::wheelbase_m>(), .dimension = dim::length, .range = Range::positive(),
     .symbol = "L", .meaning = "rear axle to front axle"},
    {.key = "cg_ahead_of_rear_axle", .at = tyre::quantity<&S::cg_ahead_of_rear_axle_m>(), .dimension = dim::length,
     .range = Range::between(0.0, kFromField, false, false), .upper_bound = "wheelbase", .symbol = "b",
     .meaning = "centre of mass ahead of the rear axle"},
    {.key = "cg_height", .at = tyre::quantity<&S::cg_height_m>(), .dimension = dim::length, .range = Range::positive(),
     .symbol = "h", .meaning = "centre of mass above the ground"},
    {.key = "roll_inertia", .at = tyre::quantity<&S::roll_inertia_kg_m2>(), .dimension = dim::inertia,
     .range = Range::positive(), .meaning = "of the whole tractor about its centre of mass"},
    {.key = "pitch_inertia", .at = tyre::quantity<&S::pitch_inertia_kg_m2>(), .dimension = dim::inertia,
     .range = Range::positive(), .meaning = "of the whole tractor about its centre of mass"},
    {.key = "yaw_inertia", .at = tyre::quantity<&S::yaw_inertia_kg_m2>(), .dimension = dim::inertia,
     .range = Range::positive(), .meaning = "of the whole tractor about its centre of mass"},
});

inline constexpr auto kRest = std::to_array<Field<TractorSpec>>({
    {.section = "front_axle", .key = "pivot_height", .at = tyre::quantity<&S::front_axle, &F::pivot_height_m>(),
     .dimension = dim::length, .range = Range::between(0.0, kFromField, false, false), .upper_bound = "cg_height",
     .symbol = "h_p", .meaning = "oscillation pivot above the ground"},
    {.section = "front_axle", .key = "oscillation_stop", .at = tyre::quantity<&S::front_axle, &F::oscillation_stop_rad>(),
     .dimension = dim::angle, .range = Range::between(0.0, 45.0 * kDeg, false, false),
     .meaning = "roll of the axle against the chassis, each way"},
    {.section = "front_axle", .key = "mass", .at = tyre::quantity<&S::front_axle, &F::mass_kg>(), .dimension = dim::mass,
     .range = Range::between(0.0, kFromField, false, false), .upper_bound = "mass",
     .meaning = "beam, hubs, front wheels and tyres (part of the tractor's mass)"},
    {.section = "front_axle", .key = "roll_inertia", .at = tyre::quantity<&S::front_axle, &F::roll_inertia_kg_m2>(),
     .dimension = dim::inertia, .range = Range::positive(), .meaning = "about its own centre of mass"},
    {.section = "front_axle", .key = "pitch_inertia", .at = tyre::quantity<&S::front_axle, &F::pitch_inertia_kg_m2>(),
     .dimension = dim::inertia, .range = Range::positive(), .meaning = "about its own centre of mass"},
    {.section = "front_axle", .key = "yaw_inertia", .at = tyre::quantity<&S::front_axle, &F::yaw_inertia_kg_m2>(),
     .dimension = dim::inertia, .range = Range::positive(), .meaning = "about its own centre of mass"},

    {.section = "driveline.engine", .key = "rated_speed", .at = tyre::quantity<&S::driveline, &D::engine, &G::rated_speed_radps>(),
     .dimension = dim::angular_speed, .range = Range::positive(), .meaning = "engine speed of rated power"},
    {.section = "driveline.engine", .key = "rated_torque", .at = tyre::quantity<&S::driveline, &D::engine, &G::rated_torque_Nm>(),
     .dimension = dim::torque, .range = Range::positive(), .meaning = "torque at rated speed"},
    {.section = "driveline.engine", .key = "torque_backup", .at = tyre::quantity<&S::driveline, &D::engine, &G::torque_backup>(),
     .dimension = dim::none, .range = Range::between(0.0, 1.0), .meaning = "peak torque / rated torque - 1"},
    {.section = "driveline.engine", .key = "peak_torque_speed",
     .at = tyre::quantity<&S::driveline, &D::engine, &G::peak_torque_speed_radps>(), .dimension = dim::angular_speed,
     .range = Range::between(0.0, kFromField, false, false), .upper_bound = "driveline.engine.rated_speed",
     .meaning = "engine speed of peak torque"},
    {.section = "driveline.engine", .key = "idle_speed", .at = tyre::quantity<&S::driveline, &D::engine, &G::idle_speed_radps>(),
     .dimension = dim::angular_speed, .range = Range::positive(), .meaning = "governed speed at zero throttle"},
    {.section = "driveline.engine", .key = "governor_droop", .at = tyre::quantity<&S::driveline, &D::engine, &G::governor_droop>(),
     .dimension = dim::none, .range = Range::between(0.0, 0.5, false, true), .meaning = "(high idle - rated) / rated speed"},
    {.section = "driveline.engine", .key = "friction_torque", .at = tyre::quantity<&S::driveline, &D::engine, &G::friction_torque_Nm>(),
     .dimension = dim::torque, .range = Range::non_negative(), .meaning = "motoring torque at rated speed, proportional to speed"},
    {.section = "driveline.engine", .key = "inertia", .at = tyre::quantity<&S::driveline, &D::engine, &G::inertia_kg_m2>(),
     .dimension = dim::inertia, .range = Range::positive(), .meaning = "engine, flywheel and gearbox input"},
    {.section = "driveline.engine", .key = "clutch_slip_speed",
     .at = tyre::quantity<&S::driveline, &D::engine, &G::clutch_slip_speed_radps>(), .dimension = dim::angular_speed,
     .range = Range::between(0.0, kFromField, true, false), .upper_bound = "driveline.engine.rated_speed",
     .meaning = "below this engine speed the clutch slips (start-up, stall)"},

    {.section = "driveline", .key = "forward_ratios", .at = tyre::list<&S::driveline, &D::forward_ratios>(),
     .dimension = dim::none, .range = Range::positive(),
     .meaning = "gearbox ratios, engine over output speed, in one value: \"16, 10.5, 7.3\""},
    {.section = "driveline", .key = "reverse_ratios", .at = tyre::list<&S::driveline, &D::reverse_ratios>(),
     .dimension = dim::none, .range = Range::positive(), .meaning = "reverse gearbox ratios, likewise"},
    {.section = "driveline", .key = "final_drive_ratio", .at = tyre::quantity<&S::driveline, &D::final_drive_ratio>(),
     .dimension = dim::none, .range = Range::positive(), .meaning = "bevel and final reduction"},
    {.section = "driveline", .key = "efficiency", .at = tyre::quantity<&S::driveline, &D::efficiency>(),
     .dimension = dim::none, .range = Range::between(0.0, 1.0, false, true), .meaning = "mechanical, engine to wheels"},
    {.section = "driveline", .key = "front_drive_available", .at = tyre::boolean<&S::driveline, &D::front_drive_available>(),
     .meaning = "the tractor has front-wheel drive (engaged by the scenario's inputs.front_drive)"},
    {.section = "driveline", .key = "front_lead", .at = tyre::quantity<&S::driveline, &D::front_lead>(),
     .dimension = dim::none, .range = Range::between(0.9, 1.2),
     .meaning = "front over rear rolling circumference speed with front drive engaged"},

    {.section = "driveline.brakes", .key = "rear_brake_torque_max",
     .at = tyre::quantity<&S::driveline, &D::brakes, &B::rear_brake_torque_max_Nm>(), .dimension = dim::torque,
     .range = Range::non_negative(), .meaning = "each rear wheel, full pedal"},
    {.section = "driveline.brakes", .key = "parking_brake_torque",
     .at = tyre::quantity<&S::driveline, &D::brakes, &B::parking_brake_torque_Nm>(), .dimension = dim::torque,
     .range = Range::non_negative(), .meaning = "each rear wheel"},
    // Brake friction is a stiff damper below this wheel speed: a held wheel creeps at most this fast.
    {.section = "driveline.brakes", .key = "lock_speed", .at = tyre::quantity<&S::driveline, &D::brakes, &B::lock_speed_radps>(),
     .dimension = dim::angular_speed, .range = Range::between(1e-9, 1.0),
     .meaning = "wheel speed below which a braked wheel counts as held"},

    {.section = "steering", .key = "max_angle", .at = tyre::quantity<&S::steering, &W::max_angle_rad>(),
     .dimension = dim::angle, .range = Range::between(0.0, 80.0 * kDeg, false, false), .meaning = "limit of the mean steer angle"},
    {.section = "steering", .key = "max_rate", .at = tyre::quantity<&S::steering, &W::max_rate_radps>(),
     .dimension = dim::angular_speed, .range = Range::positive(), .meaning = "rate limit of the steering actuator"},

    {.section = "hitch", .key = "x", .at = tyre::quantity<&S::hitch_x_m>(), .dimension = dim::length,
     .meaning = "hitch point ahead of the rear axle (negative: behind)"},
    {.section = "hitch", .key = "height", .at = tyre::quantity<&S::hitch_height_m>(), .dimension = dim::length,
     .range = Range::non_negative(), .meaning = "hitch point above the ground"},

    {.section = "ballast", .key = "front_weights", .at = tyre::quantity<&S::ballast, &Q::front_weights_kg>(),
     .dimension = dim::mass, .range = Range::non_negative(), .meaning = "front weights on the nose's carrier (cast iron)"},
    {.section = "ballast", .key = "front_weights_x", .at = tyre::quantity<&S::ballast, &Q::front_weights_x_m>(),
     .dimension = dim::length, .meaning = "their centre ahead of the rear axle"},
    {.section = "ballast", .key = "front_weights_height", .at = tyre::quantity<&S::ballast, &Q::front_weights_height_m>(),
     .dimension = dim::length, .range = Range::non_negative(), .meaning = "their centre above the ground"},
    {.section = "ballast", .key = "rear_wheel", .at = tyre::quantity<&S::ballast, &Q::rear_wheel_kg>(),
     .dimension = dim::mass, .range = Range::non_negative(), .meaning = "ballast on each rear wheel"},
    {.section = "ballast", .key = "rear_wheel_kind", .at = tyre::choice<&S::ballast, &Q::rear_wheel_kind>(),
     .choices = wheel_ballast_kinds,
     .meaning = "cast: weights at the wheel centre, spinning with it; liquid: water in the tyre, 75 % full, lying low"},
    {.section = "ballast", .key = "cast_radius_of_gyration",
     .at = tyre::quantity<&S::ballast, &Q::cast_radius_of_gyration_m>(), .dimension = dim::length,
     .range = Range::positive(), .meaning = "of cast wheel weights about the axle"},

    {.section = "low_speed", .key = "deflection_damping_ratio",
     .at = tyre::quantity<&S::low_speed, &L::deflection_damping_ratio>(), .dimension = dim::none,
     .range = Range::non_negative(), .meaning = "bristle damper of the tread deflection, of critical"},
    {.section = "low_speed", .key = "deflection_damping_fade_speed",
     .at = tyre::quantity<&S::low_speed, &L::deflection_damping_fade_speed_mps>(), .dimension = dim::speed,
     .range = Range::positive(), .meaning = "speed over which that damper fades"},
    {.section = "low_speed", .key = "rolling_resistance_hold_speed",
     .at = tyre::quantity<&S::low_speed, &L::rolling_resistance_hold_speed_mps>(), .dimension = dim::speed,
     .range = Range::positive(), .meaning = "below it rolling resistance fades to 0 at rest"},
});

// One hull point pair's keys (vehicle/tractor_spec.h, HullSpec).
template <HullPoint HullSpec::*part>
constexpr std::array<Field<TractorSpec>, 3> hull_fields(std::string_view section, std::string_view what) {
  using P = HullPoint;
  return {{
      {.section = section, .key = "x", .at = tyre::quantity<&S::hull, part, &P::x_m>(), .dimension = dim::length,
       .meaning = what},
      {.section = section, .key = "width", .at = tyre::quantity<&S::hull, part, &P::width_m>(), .dimension = dim::length,
       .range = Range::positive(), .meaning = "left point to right point"},
      {.section = section, .key = "height", .at = tyre::quantity<&S::hull, part, &P::height_m>(), .dimension = dim::length,
       .range = Range::positive(), .meaning = "above the ground, tractor on level ground"},
  }};
}

// In reading order.
inline constexpr auto kList =
    joined(kBody, axle_fields<&S::front>("front"), axle_fields<&S::rear>("rear"), kRest,
           linkage_fields<&S::three_point>("three_point_hitch", "its lower-link points ahead of the rear axle (negative: behind)"),
           linkage_fields<&S::front_linkage>("front_linkage", "its lower-link points ahead of the rear axle"),
           hull_fields<&HullSpec::bonnet>("hull.bonnet", "bonnet front corners ahead of the rear axle"),
           hull_fields<&HullSpec::mudguards>("hull.mudguards", "rear mudguard tops ahead of the rear axle"),
           hull_fields<&HullSpec::rops>("hull.rops", "safety frame (ROPS) top corners ahead of the rear axle (negative: behind)"));

inline constexpr tyre::Constraint<TractorSpec> kConstraints[] = {
    {"driveline.forward_ratios", "at least one forward gear is needed",
     [](const TractorSpec& t) { return !t.driveline.forward_ratios.empty(); }},
};

}  // namespace tractor_spec_fields

inline constexpr tyre::SpecFields<TractorSpec> kTractorSpecFields{tractor_spec_fields::kList,
                                                                  tractor_spec_fields::kConstraints, nullptr};

// Every driveline.* rule of the list on a driveline (the Driveline's own parameters). Throws
// std::invalid_argument naming `who` and the key.
void check_driveline(const DrivelineSpec& driveline, std::string_view who);

// The field of a dotted key of a tractor file; a key that is not listed does not compile.
consteval const tyre::Field<TractorSpec>& tractor_spec_field(std::string_view key) {
  return tyre::field_of(kTractorSpecFields.fields, key);
}

}  // namespace offroad::vehicle
