// One parameter of a spec (tyre::Soil, tyre::TyreSpec, vehicle::TractorSpec), described once: the
// member it fills, its key in the parameter files, its dimension, what it is when the key is absent,
// its range, and the seed's symbol and equation. A spec's list of fields is the only place where
// these are written: the loader (scenarios/spec) reads the files through it, the models' and the
// vehicle's constructors check their parameters against its ranges, the tyre-map cache key is made
// from it, and the key tables of docs/scenarios.md are generated from it.
//
// Plain data and small templates: no YAML, no unit names, no message text for users (those are
// scenarios/io's). This is the lowest layer, so that tyre/ and vehicle/ can hold their own lists.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace offroad::tyre {

// Exponents of the base dimensions. Angle is kept as a dimension of its own (SI calls it
// dimensionless) so that "29 m" for an angle is caught. Exponents may be fractional (m^2.9).
struct Dimension {
  double mass = 0.0;
  double length = 0.0;
  double time = 0.0;
  double angle = 0.0;
  bool operator==(const Dimension&) const = default;
};

namespace dim {
inline constexpr Dimension none{};
inline constexpr Dimension length{0, 1, 0, 0};
inline constexpr Dimension angle{0, 0, 0, 1};
inline constexpr Dimension time{0, 0, 1, 0};
inline constexpr Dimension mass{1, 0, 0, 0};
inline constexpr Dimension force{1, 1, -2, 0};
inline constexpr Dimension pressure{1, -1, -2, 0};
inline constexpr Dimension speed{0, 1, -1, 0};
inline constexpr Dimension per_length{0, -1, 0, 0};
inline constexpr Dimension per_angle{0, 0, 0, -1};
inline constexpr Dimension per_force{-1, -1, 2, 0};
inline constexpr Dimension force_per_length{1, 0, -2, 0};
inline constexpr Dimension force_per_angle{1, 1, -2, -1};           // N/rad: spoke K1 per radian of arc
inline constexpr Dimension force_per_length_per_angle{1, 0, -2, -1};  // N/m/rad: spoke K4, K5
inline constexpr Dimension stress_per_length{1, -2, -2, 0};  // N/m^3: C'x, C'y
inline constexpr Dimension weight_density{1, -2, -2, 0};     // N/m^3: unit weight
inline constexpr Dimension inertia{1, 2, 0, 0};              // kg m^2
inline constexpr Dimension torque{1, 2, -2, 0};              // N m
inline constexpr Dimension angular_speed{0, 0, -1, 1};       // rad/s
// Bekker moduli: K_c in N/m^(n+1), K_phi in N/m^(n+2).
constexpr Dimension force_per_length_pow(double p) { return {1, 1 - p, -2, 0}; }
}  // namespace dim

// A value's acceptable range.
struct Range {
  enum class Kind { any, positive, non_negative, range } kind = Kind::any;
  double lo = 0.0, hi = 0.0;
  bool lo_inclusive = true, hi_inclusive = true;

  static constexpr Range any() { return {}; }
  static constexpr Range positive() { return {Kind::positive}; }
  static constexpr Range non_negative() { return {Kind::non_negative}; }
  static constexpr Range between(double lo, double hi, bool lo_inclusive = true, bool hi_inclusive = true) {
    return {Kind::range, lo, hi, lo_inclusive, hi_inclusive};
  }
  // False for NaN whatever the kind but `any`.
  constexpr bool holds(double v) const {
    switch (kind) {
      case Kind::any: return true;
      case Kind::positive: return v > 0.0;
      case Kind::non_negative: return v >= 0.0;
      case Kind::range: return (lo_inclusive ? v >= lo : v > lo) && (hi_inclusive ? v <= hi : v < hi);
    }
    return false;
  }
};

// "must be > 0", "must be in [0.00314159265, 0.174532925]": the rule in SI numbers, for the messages of
// the models' and the vehicle's constructors (the loader words it for people, in scenarios/io).
std::string range_text_si(const Range& range);

// How a field's member is read and written. Numbers (quantities, whole numbers, booleans, the value
// of a choice) go through a double, which holds each of them exactly; text and lists of numbers have
// their own pair. The factories below make these from a path of pointers to members.
enum class FieldType { quantity, integer, boolean, choice, text, list };

template <class Spec>
struct Access {
  FieldType type = FieldType::quantity;
  double (*number)(const Spec&) = nullptr;
  void (*set_number)(Spec&, double) = nullptr;
  std::string (*text)(const Spec&) = nullptr;  // null for a key that is read and not kept (description)
  void (*set_text)(Spec&, std::string) = nullptr;
  std::vector<double> (*list)(const Spec&) = nullptr;
  void (*set_list)(Spec&, std::vector<double>) = nullptr;
};

// One name of a choice and the value it stands for (an enumerator, or an index).
struct Choice {
  std::string_view name{};
  int value = 0;
};

// The name of the choice that stands for `value` ("" when none does).
constexpr std::string_view choice_name_of(std::span<const Choice> choices, double value) {
  for (const Choice& c : choices)
    if (c.value == value) return c.name;
  return {};
}

// What a field is when its key is not given.
struct Absent {
  enum class Kind {
    spec_default,  // the member's default in the spec struct (the struct is the one source of defaults)
    required,      // the key must be given
    same_as,       // factor times another field's value: `field`, listed (and read) before this one
  } kind = Kind::spec_default;
  std::string_view field{};
  double factor = 1.0;
  // In this variant of the spec (e.g. a hard surface), absent means `value` instead.
  std::string_view variant{};
  double value = 0.0;
};
inline constexpr Absent required{Absent::Kind::required};
constexpr Absent same_as(std::string_view dotted_key, double factor = 1.0) {
  return {Absent::Kind::same_as, dotted_key, factor};
}
constexpr Absent required_but_in(std::string_view variant, double value) {
  return {Absent::Kind::required, {}, 1.0, variant, value};
}

template <class Spec>
struct Field {
  std::string_view section{};   // the nested mapping the key is in: "" (top level), "spoke", "driveline.engine"
  std::string_view key{};       // the key within it
  Access<Spec> at{};            // the member
  Dimension dimension{};        // of a quantity, or of each number of a list
  Absent absent{};
  Range range{};                // of a quantity, a whole number, or each number of a list
  std::string_view upper_bound{};    // dotted key of the field whose value is the range's upper end
  std::string_view exponent_from{};  // the dimension's length exponent falls by that field's value (Bekker moduli)
  std::span<const Choice> (*choices)() = nullptr;  // of a choice, in the order messages list them
  std::string_view only_for{};  // the one variant of the spec that reads the key ("" every variant)
  std::string_view symbol{};    // the seed's symbol
  std::string_view equation{};  // the seed's equation or table
  std::string_view meaning{};   // one short line

  std::string dotted() const { return section.empty() ? std::string(key) : std::string(section) + "." + std::string(key); }
  constexpr bool is(std::string_view dotted_key) const {
    if (section.empty()) return key == dotted_key;
    return dotted_key.size() == section.size() + 1 + key.size() && dotted_key.substr(0, section.size()) == section &&
           dotted_key[section.size()] == '.' && dotted_key.substr(section.size() + 1) == key;
  }
};

// A rule that ties fields together (a contact shorter than the diameter). It is reported against
// the field `key` names, and checked right after that field is read.
template <class Spec>
struct Constraint {
  std::string_view key{};   // dotted
  std::string_view rule{};  // as a message ends: "must be shorter than the diameter"
  bool (*holds)(const Spec&) = nullptr;
};

// A spec's whole description: its fields in reading order, its constraints, and the variant a
// value of it is (which decides the fields it reads; null when it has one variant only).
template <class Spec>
struct SpecFields {
  std::span<const Field<Spec>> fields{};
  std::span<const Constraint<Spec>> constraints{};
  std::string_view (*variant)(const Spec&) = nullptr;
};

// ------------------------------------------------------------------------------------------------
// Access factories: quantity<&Spec::member>(), quantity<&Spec::section, &Section::member>(), ...

namespace field_detail {
template <class>
struct member_of;
template <class Owner, class T>
struct member_of<T Owner::*> {
  using owner = Owner;
};
template <auto first>
using owner_of = typename member_of<decltype(first)>::owner;

template <class T>
constexpr double to_number(const T& v) {
  if constexpr (std::is_enum_v<T>) return static_cast<double>(static_cast<long long>(v));
  else return static_cast<double>(v);
}
template <class T>
constexpr void from_number(T& member, double v) {
  if constexpr (std::is_same_v<T, bool>) member = v != 0.0;
  else if constexpr (std::is_enum_v<T>) member = static_cast<T>(static_cast<long long>(v));
  else if constexpr (std::is_integral_v<T>) member = static_cast<T>(v);
  else member = v;
}
template <auto first, auto... rest>
constexpr Access<owner_of<first>> number_access(FieldType type) {
  using Spec = owner_of<first>;
  Access<Spec> a;
  a.type = type;
  a.number = [](const Spec& s) { return to_number(((s.*first) .* ... .* rest)); };
  a.set_number = [](Spec& s, double v) { from_number(((s.*first) .* ... .* rest), v); };
  return a;
}
}  // namespace field_detail

template <auto first, auto... rest>
constexpr auto quantity() { return field_detail::number_access<first, rest...>(FieldType::quantity); }
template <auto first, auto... rest>
constexpr auto integer() { return field_detail::number_access<first, rest...>(FieldType::integer); }
template <auto first, auto... rest>
constexpr auto boolean() { return field_detail::number_access<first, rest...>(FieldType::boolean); }
template <auto first, auto... rest>
constexpr auto choice() { return field_detail::number_access<first, rest...>(FieldType::choice); }

template <auto first, auto... rest>
constexpr auto text() {
  using Spec = field_detail::owner_of<first>;
  Access<Spec> a;
  a.type = FieldType::text;
  a.text = [](const Spec& s) -> std::string { return ((s.*first) .* ... .* rest); };
  a.set_text = [](Spec& s, std::string v) { ((s.*first) .* ... .* rest) = std::move(v); };
  return a;
}

// A key of free text that the spec does not keep (description, source).
template <class Spec>
constexpr Access<Spec> unkept_text() {
  return {FieldType::text};
}

template <auto first, auto... rest>
constexpr auto list() {
  using Spec = field_detail::owner_of<first>;
  Access<Spec> a;
  a.type = FieldType::list;
  a.list = [](const Spec& s) -> std::vector<double> { return ((s.*first) .* ... .* rest); };
  a.set_list = [](Spec& s, std::vector<double> v) { ((s.*first) .* ... .* rest) = std::move(v); };
  return a;
}

// ------------------------------------------------------------------------------------------------
// Reading a list.

// The field of that dotted key. In a constant expression a key that is not listed does not compile
// (the models name their fields so).
// Field lists made of parts (a section's keys shared by two owners, such as the axles or a draft law).
template <class T, std::size_t... N>
constexpr std::array<T, (N + ...)> joined(const std::array<T, N>&... parts) {
  std::array<T, (N + ...)> out{};
  std::size_t at = 0;
  ((std::copy(parts.begin(), parts.end(), out.begin() + at), at += N), ...);
  return out;
}

template <class Spec>
constexpr const Field<Spec>& field_of(std::span<const Field<Spec>> fields, std::string_view dotted_key) {
  for (const Field<Spec>& f : fields)
    if (f.is(dotted_key)) return f;
  throw std::out_of_range("no field of that key");  // never reached in a constant expression
}

template <class Spec>
constexpr const Field<Spec>* find_field(std::span<const Field<Spec>> fields, std::string_view dotted_key) {
  for (const Field<Spec>& f : fields)
    if (f.is(dotted_key)) return &f;
  return nullptr;
}

// The field's range with a bound taken from another field resolved on `spec`.
template <class Spec>
Range range_of(const SpecFields<Spec>& all, const Field<Spec>& f, const Spec& spec) {
  Range r = f.range;
  if (!f.upper_bound.empty()) r.hi = find_field(all.fields, f.upper_bound)->at.number(spec);
  return r;
}

// The field's dimension on `spec` (the Bekker moduli's depends on the sinkage exponent).
template <class Spec>
Dimension dimension_of(const SpecFields<Spec>& all, const Field<Spec>& f, const Spec& spec) {
  Dimension d = f.dimension;
  if (!f.exponent_from.empty()) d.length -= find_field(all.fields, f.exponent_from)->at.number(spec);
  return d;
}

template <class Spec>
bool reads(const SpecFields<Spec>& all, const Field<Spec>& f, const Spec& spec) {
  return f.only_for.empty() || (all.variant != nullptr && all.variant(spec) == f.only_for);
}

// Throws std::invalid_argument "WHO: KEY = VALUE: RULE" (SI numbers).
[[noreturn]] void throw_invalid(std::string_view who, std::string_view key, double value, std::string_view rule);
// Throws std::invalid_argument "WHO: KEY: RULE".
[[noreturn]] void throw_invalid(std::string_view who, std::string_view key, std::string_view rule);

// "spoke.radial_force_max (K1)": a field as a constructor's message names it, with the seed's symbol.
template <class Spec>
std::string label_of(const Field<Spec>& f) {
  return f.symbol.empty() ? f.dotted() : f.dotted() + " (" + std::string(f.symbol) + ")";
}

// Throws std::invalid_argument naming `who` and the key when `value` is outside the field's own
// range (a field whose bound is another field's value is checked by check_fields).
template <class Spec>
void require(const Field<Spec>& f, double value, std::string_view who) {
  if (!f.range.holds(value)) throw_invalid(who, label_of(f), value, range_text_si(f.range));
}

// Whether a dotted key lies in `section` ("" holds every key; "driveline" holds "driveline.x" and
// "driveline.engine.y").
constexpr bool in_section(std::string_view dotted_key, std::string_view section) {
  return section.empty() || (dotted_key.size() > section.size() && dotted_key.substr(0, section.size()) == section &&
                             dotted_key[section.size()] == '.');
}

// Every field the spec's variant reads, and every constraint, on a spec made in code (of `section`
// only, when one is given): what the loader checks of a file, with the same rules. Throws
// std::invalid_argument naming `who`.
template <class Spec>
void check_fields(const SpecFields<Spec>& all, const Spec& spec, std::string_view who, std::string_view section = {}) {
  for (const Field<Spec>& f : all.fields) {
    if (!reads(all, f, spec) || !in_section(f.dotted(), section)) continue;
    const Range r = range_of(all, f, spec);
    if (f.at.type == FieldType::quantity || f.at.type == FieldType::integer) {
      const double v = f.at.number(spec);
      if (!r.holds(v)) throw_invalid(who, label_of(f), v, range_text_si(r));
    } else if (f.at.type == FieldType::list) {
      for (double v : f.at.list(spec))
        if (!r.holds(v)) throw_invalid(who, label_of(f), v, "every value " + range_text_si(r));
    }
  }
  for (const Constraint<Spec>& c : all.constraints)
    if (in_section(c.key, section) && !c.holds(spec)) {
      const Field<Spec>* f = find_field(all.fields, c.key);
      if (f->at.number == nullptr) throw_invalid(who, label_of(*f), c.rule);  // a list: no one value to show
      throw_invalid(who, label_of(*f), f->at.number(spec), c.rule);
    }
}

}  // namespace offroad::tyre
