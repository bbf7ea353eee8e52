// The key tables of docs/scenarios.md for the soil, tyre and tractor files, made from their field
// lists (tyre/soil_fields.h, tyre/tyre_spec_fields.h, vehicle/tractor_spec_fields.h), so that the
// documentation says what the loader does. `build/bin/offroad-key-tables docs/scenarios.md`
// rewrites the tables there; tests/scenarios/spec/test_key_tables.cpp fails when they differ.
#pragma once

#include <string>
#include <string_view>

namespace offroad::scenarios {

// A markdown table, one row per key: key, unit, default, rule, seed symbol and equation, meaning.
std::string soil_key_table();
std::string tyre_key_table();
std::string tractor_key_table();
std::string trailer_key_table();
std::string implement_key_table();
std::string scenario_key_table();  // the keys of a single value (scenarios/spec/scenario_fields.h)
std::string study_key_table();     // the same of a study file (scenarios/spec/study_fields.h)

// The line before a generated table in the docs, and the line after it.
std::string key_table_begin(std::string_view kind);  // kind: soil, tyre, tractor, implement, trailer, scenario, study
inline constexpr std::string_view kKeyTableEnd = "<!-- end of generated key table -->";

// `markdown` with the text between each kind's begin line and the end line after it replaced by
// the kind's fresh table; a kind whose begin line is absent is left out. Throws std::runtime_error
// for a begin line without an end.
std::string with_fresh_key_tables(std::string_view markdown);

}  // namespace offroad::scenarios
