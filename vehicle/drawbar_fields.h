// The keys of a draft law (vehicle::DrawbarSpec), described once for every owner of one: the
// scenario's drawbar (scenarios/spec/scenario_fields.h) and a mounted implement's draft
// (vehicle/implement_fields.h). Units, rules and the D497 symbols live here and nowhere else.
#pragma once

#include <array>
#include <span>
#include <string_view>

#include "tyre/field.h"
#include "vehicle/drawbar.h"

namespace offroad::vehicle {

namespace drawbar_fields_detail {
inline constexpr tyre::Choice kKinds[] = {{"none", static_cast<int>(DrawbarKind::none)},
                                          {"constant", static_cast<int>(DrawbarKind::constant)},
                                          {"speed-dependent", static_cast<int>(DrawbarKind::speed_dependent)},
                                          {"asabe-d497", static_cast<int>(DrawbarKind::asabe_d497)}};
constexpr std::span<const tyre::Choice> kinds() { return kKinds; }
}  // namespace drawbar_fields_detail

// The eleven keys of the draft law at `member` (a DrawbarSpec of the owner), in `section`.
// `kind_meaning` and `depth_meaning` say what the law and its depth are to this owner.
template <auto member>
constexpr auto drawbar_fields(std::string_view section, std::string_view kind_meaning, std::string_view depth_meaning) {
  using D = DrawbarSpec;
  using Owner = tyre::field_detail::owner_of<member>;
  using tyre::Range;
  namespace dim = tyre::dim;
  return std::array<tyre::Field<Owner>, 11>{{
      {.section = section, .key = "kind", .at = tyre::choice<member, &D::kind>(), .choices = drawbar_fields_detail::kinds,
       .meaning = kind_meaning},
      {.section = section, .key = "pull", .at = tyre::quantity<member, &D::pull_N>(), .dimension = dim::force,
       .range = Range::non_negative(), .meaning = "constant: the pull"},
      {.section = section, .key = "f0", .at = tyre::quantity<member, &D::f0_N>(), .dimension = dim::force,
       .range = Range::non_negative(), .meaning = "speed-dependent: F0 of F0 + F1 v + F2 v^2"},
      {.section = section, .key = "f1", .at = tyre::quantity<member, &D::f1_N_s_per_m>(),
       .dimension = tyre::Dimension{1, 0, -1, 0}, .range = Range::non_negative(), .meaning = "speed-dependent: F1"},
      {.section = section, .key = "f2", .at = tyre::quantity<member, &D::f2_N_s2_per_m2>(),
       .dimension = tyre::Dimension{1, -1, 0, 0}, .range = Range::non_negative(), .meaning = "speed-dependent: F2"},
      {.section = section, .key = "texture_factor", .at = tyre::quantity<member, &D::texture_factor>(),
       .dimension = dim::none, .range = Range::positive(), .symbol = "F_i", .equation = "ASABE D497",
       .meaning = "asabe-d497: soil texture factor"},
      {.section = section, .key = "a", .at = tyre::quantity<member, &D::a_N_per_m2>(), .dimension = dim::pressure,
       .range = Range::non_negative(), .symbol = "A", .equation = "ASABE D497",
       .meaning = "asabe-d497: per metre of width and of depth"},
      {.section = section, .key = "b", .at = tyre::quantity<member, &D::b_N_s_per_m3>(),
       .dimension = tyre::Dimension{1, -2, -1, 0}, .range = Range::non_negative(), .symbol = "B", .equation = "ASABE D497",
       .meaning = "asabe-d497: per m/s of speed"},
      {.section = section, .key = "c", .at = tyre::quantity<member, &D::c_N_s2_per_m4>(),
       .dimension = tyre::Dimension{1, -3, 0, 0}, .range = Range::non_negative(), .symbol = "C", .equation = "ASABE D497",
       .meaning = "asabe-d497: per (m/s)^2 of speed"},
      {.section = section, .key = "width", .at = tyre::quantity<member, &D::width_m>(), .dimension = dim::length,
       .range = Range::non_negative(), .symbol = "W", .equation = "ASABE D497", .meaning = "asabe-d497: implement width"},
      {.section = section, .key = "depth", .at = tyre::quantity<member, &D::depth_m>(), .dimension = dim::length,
       .range = Range::non_negative(), .symbol = "T", .equation = "ASABE D497", .meaning = depth_meaning},
  }};
}

}  // namespace offroad::vehicle
