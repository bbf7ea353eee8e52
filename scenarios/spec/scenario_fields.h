// The scenario file's fields of a single value (scenarios/spec/scenario.h), described once: key,
// dimension, default (the Scenario struct's), rule and meaning. The scenario reader
// (scenario_file.cpp) reads each through this list, and the scenario table of docs/scenarios.md is
// generated from it. The structured keys (timelines of `inputs`, `terrain.zones`, points and
// `video.size`, `tractor_set`) are read by the reader itself and listed in the docs beside the table.
#pragma once

#include <array>
#include <numbers>

#include "scenarios/spec/scenario.h"
#include "tyre/field.h"
#include "vehicle/drawbar_fields.h"

namespace offroad::scenarios {

namespace scenario_fields_detail {
using tyre::Choice;
using tyre::Field;
using tyre::Range;
namespace dim = tyre::dim;
inline constexpr double kDeg = std::numbers::pi / 180.0;
inline constexpr tyre::Dimension kPerSecond{0, 0, -1, 0};
inline constexpr tyre::Dimension kSecondPerMetre{0, -1, 1, 0};

constexpr std::array kSwitch{Choice{"off", 0}, Choice{"on", 1}};
constexpr std::array kShapes{Choice{"flat", static_cast<int>(TerrainSpec::Shape::flat)},
                             Choice{"plane", static_cast<int>(TerrainSpec::Shape::plane)},
                             Choice{"heightfield", static_cast<int>(TerrainSpec::Shape::heightfield)},
                             Choice{"tilt_table", static_cast<int>(TerrainSpec::Shape::tilt_table)}};
constexpr std::array kLaws{Choice{"pure-pursuit", 0}, Choice{"stanley", 1}};
constexpr std::array kCourses{Choice{"none", static_cast<int>(CourseSpec::Kind::none)},
                              Choice{"iso3888-1", static_cast<int>(CourseSpec::Kind::iso3888_1)},
                              Choice{"cones", static_cast<int>(CourseSpec::Kind::cones)},
                              Choice{"circle", static_cast<int>(CourseSpec::Kind::circle)}};
constexpr std::array kConeHit{Choice{"continue", 0}, Choice{"stop", 1}};
constexpr std::array kCameras{Choice{"chase", static_cast<int>(render::CameraMode::chase)},
                              Choice{"side", static_cast<int>(render::CameraMode::side)},
                              Choice{"top", static_cast<int>(render::CameraMode::top)},
                              Choice{"fixed", static_cast<int>(render::CameraMode::fixed)}};
constexpr std::array kAntialiasing{Choice{"edge-filter", static_cast<int>(render::Antialiasing::edge_filter)},
                                   Choice{"multisample", static_cast<int>(render::Antialiasing::multisample)},
                                   Choice{"none", static_cast<int>(render::Antialiasing::none)}};
template <const auto& list>
constexpr std::span<const Choice> choices_of() {
  return list;
}

using S = Scenario;
inline constexpr Field<S> kFieldsBeforeDrawbar[] = {
    {.key = "name", .at = tyre::text<&S::name>(), .absent = tyre::required,
     .meaning = "names the output folder out/NAME: letters, digits, '.', '_', '-', not starting with '.'"},
    {.key = "description", .at = tyre::text<&S::description>(), .meaning = "free text"},
    {.key = "tractor", .at = tyre::text<&S::tractor>(), .meaning = "tractor file name (scenarios/tractors) or path"},
    {.key = "trailer", .at = tyre::text<&S::trailer>(),
     .meaning = "trailer file name (scenarios/trailers) or path, on the tractor's drawbar hitch; absent: no trailer"},
    {.section = "terrain", .key = "shape", .at = tyre::choice<&S::terrain, &TerrainSpec::shape>(),
     .choices = &choices_of<kShapes>, .meaning = "the ground's shape"},
    {.section = "terrain", .key = "slope", .at = tyre::quantity<&S::terrain, &TerrainSpec::slope_rad>(),
     .dimension = dim::angle, .range = Range::between(0.0, 60.0 * kDeg), .meaning = "plane: its slope"},
    {.section = "terrain", .key = "uphill_azimuth", .at = tyre::quantity<&S::terrain, &TerrainSpec::uphill_azimuth_rad>(),
     .dimension = dim::angle, .meaning = "plane, tilt_table: the direction it rises, from +x towards +y"},
    {.section = "terrain", .key = "tilt_rate", .at = tyre::quantity<&S::terrain, &TerrainSpec::tilt_rate_radps>(),
     .dimension = dim::angular_speed, .range = Range::between(0.0, 5.0 * kDeg, false, true), .only_for = "tilt_table",
     .meaning = "the platform's tilting rate (quasi-static: ISO 16231-2 tilts slowly)"},
    {.section = "terrain", .key = "tilt_hold", .at = tyre::quantity<&S::terrain, &TerrainSpec::tilt_hold_s>(),
     .dimension = dim::time, .range = Range::non_negative(), .only_for = "tilt_table",
     .meaning = "level time before the tilting starts (the tractor settles)"},
    {.section = "terrain", .key = "tilt_max", .at = tyre::quantity<&S::terrain, &TerrainSpec::tilt_max_rad>(),
     .dimension = dim::angle, .range = Range::between(0.0, 80.0 * kDeg, false, true), .only_for = "tilt_table",
     .meaning = "the platform's largest angle, held once reached"},
    {.section = "terrain", .key = "file", .at = tyre::text<&S::terrain, &TerrainSpec::heightfield_file>(),
     .absent = tyre::required, .only_for = "heightfield",
     .meaning = "a grayscale PNG (black z_min, white z_max) or a CSV grid of heights, relative to the scenario file"},
    {.section = "terrain", .key = "spacing", .at = tyre::quantity<&S::terrain, &TerrainSpec::heightfield_spacing_m>(),
     .dimension = dim::length, .range = Range::positive(), .only_for = "heightfield", .meaning = "grid spacing"},
    {.section = "terrain", .key = "z_min", .at = tyre::quantity<&S::terrain, &TerrainSpec::heightfield_z_min_m>(),
     .dimension = dim::length, .only_for = "heightfield", .meaning = "PNG: the height of black"},
    {.section = "terrain", .key = "z_max", .at = tyre::quantity<&S::terrain, &TerrainSpec::heightfield_z_max_m>(),
     .dimension = dim::length, .only_for = "heightfield", .meaning = "PNG: the height of white"},
    {.section = "terrain", .key = "soil", .at = tyre::text<&S::terrain, &TerrainSpec::soil>(),
     .meaning = "soil name (scenarios/soils) or path, everywhere outside the zones"},
    {.section = "terrain", .key = "memory", .at = tyre::choice<&S::terrain, &TerrainSpec::memory>(),
     .choices = &choices_of<kSwitch>,
     .meaning = "on: the soil keeps the ruts and compaction wheels leave (every soft soil needs k_0, A_u); off: fresh soil under every wheel at every instant"},
    {.section = "terrain", .key = "cell_size", .at = tyre::quantity<&S::terrain, &TerrainSpec::cell_size_m>(),
     .dimension = dim::length, .range = Range::between(0.01, 0.25),
     .meaning = "side of the memory's square cells (12 bytes each, only where wheels have been)"},
    {.section = "initial", .key = "x", .at = tyre::quantity<&S::initial, &InitialState::x_m>(), .dimension = dim::length,
     .meaning = "start of the vehicle origin (the ground under the rear axle's centre)"},
    {.section = "initial", .key = "y", .at = tyre::quantity<&S::initial, &InitialState::y_m>(), .dimension = dim::length,
     .meaning = "start of the vehicle origin"},
    {.section = "initial", .key = "heading", .at = tyre::quantity<&S::initial, &InitialState::heading_rad>(),
     .dimension = dim::angle, .meaning = "start heading, from +x towards +y"},
    {.section = "initial", .key = "speed", .at = tyre::quantity<&S::initial, &InitialState::speed_mps>(),
     .dimension = dim::speed, .range = Range::between(0.0, 20.0), .meaning = "start speed, wheels rolling freely"},
    {.key = "duration", .at = tyre::quantity<&S::duration_s>(), .dimension = dim::time, .absent = tyre::required,
     .range = Range::between(0.0, 3600.0, false, true), .meaning = "simulated time"},
    {.key = "time_step", .at = tyre::quantity<&S::time_step_s>(), .dimension = dim::time,
     .range = Range::between(1e-5, 0.01), .meaning = "the fixed step"},
    {.key = "output_rate", .at = tyre::quantity<&S::output_rate_hz>(), .dimension = kPerSecond,
     .range = Range::between(0.1, 10000.0), .meaning = "rows a second in timeseries.csv; at most one a step"},
    {.section = "drivers.speed", .key = "proportional", .at = tyre::quantity<&S::speed_driver, &SpeedDriverSpec::proportional_per_mps>(),
     .dimension = kSecondPerMetre, .range = Range::non_negative(), .meaning = "PI speed driver: throttle per m/s of error"},
    {.section = "drivers.speed", .key = "integral", .at = tyre::quantity<&S::speed_driver, &SpeedDriverSpec::integral_per_m>(),
     .dimension = dim::per_length, .range = Range::non_negative(), .meaning = "PI speed driver: throttle per m of integrated error"},
    {.section = "drivers.path", .key = "preview", .at = tyre::quantity<&S::path_driver, &PathDriverSpec::preview_m>(),
     .dimension = dim::length, .range = Range::positive(), .meaning = "path driver: look-ahead distance"},
    {.section = "drivers.path", .key = "law", .at = tyre::choice<&S::path_driver, &PathDriverSpec::stanley>(),
     .choices = &choices_of<kLaws>, .meaning = "path driver: steering law"},
    {.section = "drivers.path", .key = "gain", .at = tyre::quantity<&S::path_driver, &PathDriverSpec::stanley_gain>(),
     .dimension = kPerSecond, .range = Range::positive(), .meaning = "Stanley: rad of steer per m of error at 1 m/s"},
};
inline constexpr Field<S> kFieldsAfterDrawbar[] = {
    {.key = "implement", .at = tyre::text<&S::implements, &ImplementsSpec::rear>(),
     .meaning = "a mounted implement on the three-point hitch: file name (scenarios/implements) or path; empty: none"},
    {.key = "front_implement", .at = tyre::text<&S::implements, &ImplementsSpec::front>(),
     .meaning = "a mounted implement on the front linkage (a front weight block, a mower); empty: none"},
    {.section = "draft_control", .key = "set_draft",
     .at = tyre::quantity<&S::implements, &ImplementsSpec::draft_control, &vehicle::DraftControl::set_draft_N>(),
     .dimension = dim::force, .range = Range::non_negative(),
     .meaning = "draft control of the rear implement: the draft the hitch lifts and lowers to hold (0: off, inputs.lift sets it)"},
    {.section = "draft_control", .key = "band",
     .at = tyre::quantity<&S::implements, &ImplementsSpec::draft_control, &vehicle::DraftControl::band_N>(),
     .dimension = dim::force, .range = Range::positive(),
     .meaning = "the draft error that moves the hitch at its full lift rate"},
    {.section = "course", .key = "kind", .at = tyre::choice<&S::course, &CourseSpec::kind>(),
     .choices = &choices_of<kCourses>,
     .meaning = "iso3888-1 (cones and centreline from the vehicle width), circle (ISO 4138), cones, none"},
    {.section = "course", .key = "vehicle_width", .at = tyre::quantity<&S::course, &CourseSpec::vehicle_width_m>(),
     .dimension = dim::length, .range = Range::positive(), .symbol = "b", .equation = "ISO 3888-1",
     .meaning = "iso3888-1: the lane widths' b"},
    {.section = "course", .key = "offset", .at = tyre::quantity<&S::course, &CourseSpec::offset_m>(),
     .dimension = dim::length, .meaning = "iso3888-1: lateral offset of section 2's lane"},
    {.section = "course", .key = "radius", .at = tyre::quantity<&S::course, &CourseSpec::radius_m>(),
     .dimension = dim::length, .meaning = "circle: radius (> 0 turns left, < 0 right); |radius| >= 5 m"},
    {.section = "course", .key = "laps", .at = tyre::integer<&S::course, &CourseSpec::laps>(),
     .range = Range::between(1.0, 100.0), .meaning = "circle: laps of centreline"},
    {.section = "stop.stall", .key = "enabled", .at = tyre::boolean<&S::stop, &StopSpec::stall>(),
     .meaning = "stall rule on (default: on when stop.stall is given)"},
    {.section = "stop.stall", .key = "speed_below", .at = tyre::quantity<&S::stop, &StopSpec::stall_speed_mps>(),
     .dimension = dim::speed, .range = Range::positive(), .meaning = "stall: forward speed below this ..."},
    {.section = "stop.stall", .key = "slip_above", .at = tyre::quantity<&S::stop, &StopSpec::stall_slip>(),
     .dimension = dim::none, .range = Range::between(0.0, 1.0, false, false),
     .meaning = "... while the rear wheels' mean slip is above this ..."},
    {.section = "stop.stall", .key = "hold", .at = tyre::quantity<&S::stop, &StopSpec::stall_hold_s>(),
     .dimension = dim::time, .range = Range::non_negative(), .meaning = "... for this long"},
    {.section = "stop.stall", .key = "stop", .at = tyre::boolean<&S::stop, &StopSpec::stop_on_stall>(),
     .meaning = "a stall ends the run (else it is recorded and the run goes on)"},
    {.section = "stop", .key = "rollover_roll", .at = tyre::quantity<&S::stop, &StopSpec::rollover_roll_rad>(),
     .dimension = dim::angle, .range = Range::between(0.0, 90.0 * kDeg, false, true),
     .meaning = "roll that ends the run with a rollover (so does one side's wheels all off the ground)"},
    {.section = "stop", .key = "rollover_to_ground_contact",
     .at = tyre::boolean<&S::stop, &StopSpec::rollover_to_ground_contact>(),
     .meaning = "the rollover rule only records its event; the run goes on to the hull's first ground contact"},
    {.section = "stop", .key = "off_course", .at = tyre::quantity<&S::stop, &StopSpec::off_course_m>(),
     .dimension = dim::length, .range = Range::positive(),
     .meaning = "distance from the course centreline that ends the run (off when not given)"},
    {.section = "stop", .key = "cone_hit", .at = tyre::choice<&S::stop, &StopSpec::stop_on_cone_hit>(),
     .choices = &choices_of<kConeHit>, .meaning = "what a cone hit does"},
    {.section = "video", .key = "fps", .at = tyre::integer<&S::video, &VideoSpec::fps>(), .range = Range::between(1.0, 240.0),
     .meaning = "frame rate"},
    {.section = "video", .key = "camera", .at = tyre::choice<&S::video, &VideoSpec::camera>(),
     .choices = &choices_of<kCameras>, .meaning = "the camera"},
    {.section = "video", .key = "force_arrows", .at = tyre::boolean<&S::video, &VideoSpec::force_arrows>(),
     .meaning = "force arrows at the contacts"},
    {.section = "video", .key = "antialiasing", .at = tyre::choice<&S::video, &VideoSpec::antialiasing>(),
     .choices = &choices_of<kAntialiasing>,
     .meaning = "edge-filter (a post-process on the video sink's thread), multisample (slow in llvmpipe), none"},
    {.section = "video", .key = "samples", .at = tyre::integer<&S::video, &VideoSpec::samples>(),
     .range = Range::between(2.0, 8.0), .meaning = "multisample: samples a pixel"},
};
inline constexpr auto kFields =
    tyre::joined(std::to_array(kFieldsBeforeDrawbar),
                 vehicle::drawbar_fields<&S::drawbar>("drawbar", "the hitch load's law (a pull timeline in inputs makes it constant)",
                                                      "asabe-d497: tillage depth"),
                 std::to_array(kFieldsAfterDrawbar));
}  // namespace scenario_fields_detail

inline constexpr tyre::SpecFields<Scenario> kScenarioFields{scenario_fields_detail::kFields, {}, nullptr};

}  // namespace offroad::scenarios
