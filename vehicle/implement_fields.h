// The fields of an implement file (kind: implement) and of vehicle::ImplementSpec, described once
// (tyre/field.h): the loader reads them, MountedImplement's owner checks a spec with the same rules,
// and the docs' key table is made from them. Every key is optional but the name.
#pragma once

#include <array>

#include "tyre/field.h"
#include "vehicle/drawbar_fields.h"
#include "vehicle/implement.h"

namespace offroad::vehicle {

namespace implement_fields_detail {
using tyre::Field;
using tyre::Range;
namespace dim = tyre::dim;
using I = ImplementSpec;

inline constexpr auto kBody = std::to_array<Field<ImplementSpec>>({
    {.key = "name", .at = tyre::text<&I::name>(), .absent = tyre::required, .meaning = "the implement's name (its file's name)"},
    {.key = "description", .at = tyre::unkept_text<I>(), .meaning = "free text"},
    {.key = "source", .at = tyre::unkept_text<I>(), .meaning = "free text: where the figures come from"},
    {.key = "mass", .at = tyre::quantity<&I::mass_kg>(), .dimension = dim::mass, .range = Range::positive(),
     .meaning = "the implement's mass"},
    {.key = "cg_distance", .at = tyre::quantity<&I::cg_distance_m>(), .dimension = dim::length,
     .range = Range::non_negative(), .meaning = "centre of mass from the lower-link points, away from the tractor"},
    {.key = "cg_height", .at = tyre::quantity<&I::cg_height_m>(), .dimension = dim::length,
     .meaning = "centre of mass above the ground in the working position (lift 0)"},
    {.key = "roll_inertia", .at = tyre::quantity<&I::roll_inertia_kg_m2>(), .dimension = dim::inertia,
     .range = Range::positive(), .meaning = "about its centre of mass"},
    {.key = "pitch_inertia", .at = tyre::quantity<&I::pitch_inertia_kg_m2>(), .dimension = dim::inertia,
     .range = Range::positive(), .meaning = "about its centre of mass"},
    {.key = "yaw_inertia", .at = tyre::quantity<&I::yaw_inertia_kg_m2>(), .dimension = dim::inertia,
     .range = Range::positive(), .meaning = "about its centre of mass"},
    {.key = "resistance_distance", .at = tyre::quantity<&I::resistance_distance_m>(), .dimension = dim::length,
     .range = Range::non_negative(), .meaning = "centre of resistance from the lower-link points, away from the tractor"},
    {.key = "resistance_height", .at = tyre::quantity<&I::resistance_height_m>(), .dimension = dim::length,
     .meaning = "centre of resistance above the ground at lift 0 (negative: in the soil)"},
    {.key = "vertical_draft_ratio", .at = tyre::quantity<&I::vertical_draft_ratio>(), .dimension = dim::none,
     .range = Range::between(-1.0, 1.0), .meaning = "downward soil force on the tool per unit of draft"},
});

inline constexpr auto kList = tyre::joined(
    kBody, drawbar_fields<&I::draft>("draft", "the draft's law (the drawbar's laws, drawbar.h)",
                                     "working depth at lift 0 (D497's T): the draft scales with the depth worked; 0: the tool does not work the soil"));
}  // namespace implement_fields_detail

inline constexpr tyre::SpecFields<ImplementSpec> kImplementSpecFields{implement_fields_detail::kList, {}, nullptr};

}  // namespace offroad::vehicle
