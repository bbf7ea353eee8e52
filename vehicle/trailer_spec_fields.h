// The fields of a trailer file (kind: trailer) and of vehicle::TrailerSpec, described once
// (tyre/field.h): the loader reads them, the Trailer's constructor checks a spec with the same
// rules, and the docs' key table is made from them. Every key is optional but the name.
#pragma once

#include <array>

#include "tyre/field.h"
#include "vehicle/tractor_spec_fields.h"
#include "vehicle/trailer_spec.h"

namespace offroad::vehicle {

namespace trailer_spec_fields {

using tyre::Field;
using tyre::Range;
namespace dim = tyre::dim;
using S = TrailerSpec;
using A = AxleSpec;

// The axle's tyre model as a choice of the registry (as a tractor axle's).
constexpr tyre::Access<TrailerSpec> tyre_model_access() {
  tyre::Access<TrailerSpec> a;
  a.type = tyre::FieldType::choice;
  a.number = [](const TrailerSpec& s) {
    return static_cast<double>(tractor_spec_fields::tyre_model_index(s.axle.tyre_model));
  };
  a.set_number = [](TrailerSpec& s, double v) { s.axle.tyre_model = tractor_spec_fields::tyre_model_at(static_cast<int>(v)); };
  return a;
}

inline constexpr auto kList = std::to_array<Field<TrailerSpec>>({
    {.key = "name", .at = tyre::text<&S::name>(), .absent = tyre::required, .meaning = "the trailer's name (its file's name)"},
    {.key = "description", .at = tyre::unkept_text<S>(), .meaning = "free text"},
    {.key = "source", .at = tyre::unkept_text<S>(), .meaning = "free text: where the figures come from"},
    {.section = "empty", .key = "mass", .at = tyre::quantity<&S::empty_mass_kg>(), .dimension = dim::mass,
     .range = Range::positive(), .meaning = "the empty trailer: frame, body, drawbar, axle, wheels"},
    {.section = "empty", .key = "cg_ahead_of_axle", .at = tyre::quantity<&S::empty_cg_ahead_of_axle_m>(),
     .dimension = dim::length, .meaning = "its centre of mass ahead of the axle (negative: behind)"},
    {.section = "empty", .key = "cg_height", .at = tyre::quantity<&S::empty_cg_height_m>(), .dimension = dim::length,
     .range = Range::positive(), .meaning = "its centre of mass above the ground"},
    {.section = "empty", .key = "roll_inertia", .at = tyre::quantity<&S::empty_roll_inertia_kg_m2>(),
     .dimension = dim::inertia, .range = Range::positive(), .meaning = "of the empty trailer about its centre of mass"},
    {.section = "empty", .key = "pitch_inertia", .at = tyre::quantity<&S::empty_pitch_inertia_kg_m2>(),
     .dimension = dim::inertia, .range = Range::positive(), .meaning = "of the empty trailer about its centre of mass"},
    {.section = "empty", .key = "yaw_inertia", .at = tyre::quantity<&S::empty_yaw_inertia_kg_m2>(),
     .dimension = dim::inertia, .range = Range::positive(), .meaning = "of the empty trailer about its centre of mass"},
    {.section = "drawbar", .key = "length", .at = tyre::quantity<&S::drawbar_length_m>(), .dimension = dim::length,
     .range = Range::positive(), .symbol = "l", .meaning = "hitch eye ahead of the axle, horizontal"},
    {.section = "drawbar", .key = "eye_height", .at = tyre::quantity<&S::hitch_eye_height_m>(), .dimension = dim::length,
     .range = Range::non_negative(), .meaning = "hitch eye above the ground, trailer level"},
    {.section = "payload", .key = "mass", .at = tyre::quantity<&S::payload_mass_kg>(), .dimension = dim::mass,
     .range = Range::non_negative(), .meaning = "the load carried (0: empty)"},
    {.section = "payload", .key = "cg_ahead_of_axle", .at = tyre::quantity<&S::payload_cg_ahead_of_axle_m>(),
     .dimension = dim::length, .meaning = "the payload's centre ahead of the axle"},
    {.section = "payload", .key = "cg_height", .at = tyre::quantity<&S::payload_cg_height_m>(), .dimension = dim::length,
     .range = Range::positive(), .meaning = "the payload's centre above the ground"},
    {.section = "payload", .key = "length", .at = tyre::quantity<&S::payload_length_m>(), .dimension = dim::length,
     .range = Range::non_negative(), .meaning = "the payload as a uniform box: along the trailer (all 0: a point mass)"},
    {.section = "payload", .key = "width", .at = tyre::quantity<&S::payload_width_m>(), .dimension = dim::length,
     .range = Range::non_negative(), .meaning = "the box across"},
    {.section = "payload", .key = "height", .at = tyre::quantity<&S::payload_height_m>(), .dimension = dim::length,
     .range = Range::non_negative(), .meaning = "the box's height"},
    {.section = "axle", .key = "tyre", .at = tyre::text<&S::axle, &A::tyre>(),
     .meaning = "tyre file name (scenarios/tyres) or path; a relative path is looked for beside the trailer file first"},
    {.section = "axle", .key = "tyre_model", .at = tyre_model_access(), .choices = tractor_spec_fields::tyre_models,
     .meaning = "tyre model (offroad list models); \"\" = the project's default model, spoke"},
    {.section = "axle", .key = "tyre_map", .at = tyre::choice<&S::axle, &A::tyre_map>(),
     .choices = tractor_spec_fields::map_modes, .meaning = "tabulate the model once and interpolate each step: auto = for the slow models"},
    {.section = "axle", .key = "track", .at = tyre::quantity<&S::axle, &A::track_m>(), .dimension = dim::length,
     .range = Range::positive(), .meaning = "wheel centre to wheel centre"},
    {.section = "axle", .key = "wheel_inertia", .at = tyre::quantity<&S::axle, &A::wheel_inertia_kg_m2>(),
     .dimension = dim::inertia, .range = Range::positive(), .meaning = "spin inertia of one wheel and tyre"},
    {.section = "axle", .key = "tyre_vertical_damping_ratio", .at = tyre::quantity<&S::axle, &A::tyre_vertical_damping_ratio>(),
     .dimension = dim::none, .range = Range::between(0.0, 2.0),
     .meaning = "damping of the wheel's vertical load, of critical for its static load"},
    {.section = "brakes", .key = "torque_max", .at = tyre::quantity<&S::brake_torque_max_Nm>(), .dimension = dim::torque,
     .range = Range::non_negative(), .meaning = "each wheel, at inputs.trailer_brake 1"},
    {.section = "brakes", .key = "lock_speed", .at = tyre::quantity<&S::brake_lock_speed_radps>(),
     .dimension = dim::angular_speed, .range = Range::between(1e-9, 1.0),
     .meaning = "wheel speed below which a braked wheel counts as held"},
});

// The loaded centre of mass ahead of the axle (as loaded_mass gives it, written out here so that the
// list stays constexpr).
constexpr double loaded_cg_ahead_of_axle_m(const TrailerSpec& t) {
  return (t.empty_mass_kg * t.empty_cg_ahead_of_axle_m + t.payload_mass_kg * t.payload_cg_ahead_of_axle_m) /
         (t.empty_mass_kg + t.payload_mass_kg);
}

inline constexpr tyre::Constraint<TrailerSpec> kConstraints[] = {
    // Outside, one of the static loads (axle or hitch) would pull instead of push.
    // Reported at the payload's centre, the value a file most often moves (read after the drawbar and
    // the empty trailer).
    {"payload.cg_ahead_of_axle", "must put the loaded trailer's centre of mass ahead of the axle and behind the hitch eye",
     [](const TrailerSpec& t) {
       const double c = loaded_cg_ahead_of_axle_m(t);
       return c > 0.0 && c < t.drawbar_length_m;
     }},
};

}  // namespace trailer_spec_fields

inline constexpr tyre::SpecFields<TrailerSpec> kTrailerSpecFields{trailer_spec_fields::kList,
                                                                  trailer_spec_fields::kConstraints, nullptr};

// The field of a dotted key of a trailer file; a key that is not listed does not compile.
consteval const tyre::Field<TrailerSpec>& trailer_spec_field(std::string_view key) {
  return tyre::field_of(kTrailerSpecFields.fields, key);
}

}  // namespace offroad::vehicle
