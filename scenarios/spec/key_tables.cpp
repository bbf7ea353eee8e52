#include "scenarios/spec/key_tables.h"

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "scenarios/io/units.h"
#include "scenarios/io/yaml_reader.h"
#include "scenarios/spec/scenario_fields.h"
#include "scenarios/spec/study_fields.h"
#include "tyre/soil_fields.h"
#include "tyre/tyre_spec_fields.h"
#include "vehicle/implement_fields.h"
#include "vehicle/tractor_spec_fields.h"
#include "vehicle/trailer_spec_fields.h"

namespace offroad::scenarios {

namespace {


std::string code(std::string_view text) { return text.empty() ? std::string() : "`" + std::string(text) + "`"; }

std::string choice_name(std::string_view name) { return name.empty() ? std::string("\"\"") : std::string(name); }

// "N/m^(n+1)": a dimension whose length exponent falls by another field's value, written with that
// field's symbol; the lists use it for force-based dimensions only (the Bekker moduli).
template <class Spec>
std::string unit_of(const tyre::SpecFields<Spec>& all, const tyre::Field<Spec>& f) {
  if (f.at.type != tyre::FieldType::quantity && f.at.type != tyre::FieldType::list) return "";
  if (f.exponent_from.empty()) return code(si_unit(f.dimension));
  const tyre::Field<Spec>* by = tyre::find_field(all.fields, f.exponent_from);
  const double rest = 1.0 - f.dimension.length;  // N/m^(p) at the field's value 0: p = 1 - length exponent
  return code("N/m^(" + std::string(by->symbol) + "+" + six_figures(rest) + ")");
}

template <class Spec>
std::string default_of(const tyre::SpecFields<Spec>& all, const tyre::Field<Spec>& f, const Spec& defaults) {
  using tyre::Absent;
  const std::string only = f.only_for.empty() ? "" : " (" + std::string(f.only_for) + ")";
  switch (f.absent.kind) {
    case Absent::Kind::required: {
      std::string text = "required" + only;
      if (!f.absent.variant.empty())
        text += "; " + format_for_humans(f.absent.value, f.dimension) + " (" + std::string(f.absent.variant) + ")";
      return text;
    }
    case Absent::Kind::same_as:
      return (f.absent.factor == 1.0 ? "= " : "= " + six_figures(f.absent.factor) + " x ") + std::string(f.absent.field) + only;
    case Absent::Kind::spec_default: break;
  }
  const tyre::Access<Spec>& a = f.at;
  std::string text;
  switch (a.type) {
    case tyre::FieldType::quantity: text = format_for_humans(a.number(defaults), tyre::dimension_of(all, f, defaults)); break;
    case tyre::FieldType::integer: text = six_figures(a.number(defaults)); break;
    case tyre::FieldType::boolean: text = a.number(defaults) != 0.0 ? "true" : "false"; break;
    case tyre::FieldType::choice:
      text = choice_name(tyre::choice_name_of(f.choices(), a.number(defaults)));
      break;
    case tyre::FieldType::text: text = a.text != nullptr ? a.text(defaults) : ""; break;
    case tyre::FieldType::list: {
      std::vector<std::string> values;
      for (double v : a.list(defaults)) values.push_back(six_figures(v));
      text = joined(values);
      break;
    }
  }
  return text + only;
}

// "must be in [0 deg, 90 deg)" -> "[0 deg, 90 deg)", "must be > 0 Pa" -> "> 0 Pa".
std::string without_must(std::string text) {
  for (std::string_view lead : {"must be in ", "must be "})
    if (text.rfind(lead, 0) == 0) return text.substr(lead.size());
  return text;
}

template <class Spec>
std::string rule_of(const tyre::SpecFields<Spec>& all, const tyre::Field<Spec>& f) {
  std::string text;
  // The Bekker moduli's unit depends on the soil: their bounds are shown as plain numbers.
  const Dimension d = f.exponent_from.empty() ? f.dimension : dim::none;
  switch (f.at.type) {
    case tyre::FieldType::quantity:
    case tyre::FieldType::integer:
    case tyre::FieldType::list: {
      const tyre::Range& r = f.range;
      if (!f.upper_bound.empty()) {
        text = std::string(r.lo_inclusive ? "[" : "(") + format_for_humans(r.lo, d) + ", " + std::string(f.upper_bound) +
               (r.hi_inclusive ? "]" : ")");
      } else if (f.at.type == tyre::FieldType::integer) {
        text = "[" + six_figures(r.lo) + ", " + six_figures(r.hi) + "]";
      } else {
        text = without_must(Rule(r).text(d));
      }
      if (f.at.type == tyre::FieldType::list && !text.empty()) text = "each " + text;
      break;
    }
    case tyre::FieldType::boolean: text = "true, false"; break;
    case tyre::FieldType::choice: {
      std::vector<std::string> names;
      for (const tyre::Choice& c : f.choices()) names.push_back(choice_name(c.name));
      text = joined(names);
      break;
    }
    case tyre::FieldType::text: break;
  }
  for (const tyre::Constraint<Spec>& c : all.constraints)
    if (f.is(c.key)) text += (text.empty() ? "" : "; ") + without_must(std::string(c.rule));
  return text;
}

template <class Spec>
std::string seed_of(const tyre::Field<Spec>& f) {
  if (f.symbol.empty()) return std::string(f.equation);
  return std::string(f.symbol) + (f.equation.empty() ? "" : ", " + std::string(f.equation));
}

// A cell of a markdown table: a '|' in it would end the cell.
std::string cell(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

template <class Spec>
std::string table(const tyre::SpecFields<Spec>& all, const Spec& defaults) {
  std::string out = "| key | unit | default | rule | seed | meaning |\n|---|---|---|---|---|---|\n";
  for (const tyre::Field<Spec>& f : all.fields) {
    out += "| " + cell(f.dotted()) + " | " + cell(unit_of(all, f)) + " | " + cell(default_of(all, f, defaults)) + " | " +
           cell(rule_of(all, f)) + " | " + cell(seed_of(f)) + " | " + cell(f.meaning) + " |\n";
  }
  return out;
}

struct Kind {
  std::string_view name;
  std::string_view list;  // the header it is generated from
  std::string (*table)();
};

const Kind kKinds[] = {{"soil", "tyre/soil_fields.h", &soil_key_table},
                       {"tyre", "tyre/tyre_spec_fields.h", &tyre_key_table},
                       {"tractor", "vehicle/tractor_spec_fields.h", &tractor_key_table},
                       {"implement", "vehicle/implement_fields.h", &implement_key_table},
                       {"trailer", "vehicle/trailer_spec_fields.h", &trailer_key_table},
                       {"scenario", "scenarios/spec/scenario_fields.h", &scenario_key_table},
                       {"study", "scenarios/spec/study_fields.h", &study_key_table}};

}  // namespace

std::string soil_key_table() {
  std::string out = table(tyre::kSoilFields, tyre::Soil{});
  // The hard surface's keys, as its variant reads them (but the name, free text and the surface).
  tyre::Soil hard;
  hard.is_hard = true;
  std::vector<std::string> keys;
  for (const tyre::Field<tyre::Soil>& f : tyre::kSoilFields.fields) {
    const bool free_text = f.at.type == tyre::FieldType::text;
    if (!free_text && f.at.type != tyre::FieldType::choice && tyre::reads(tyre::kSoilFields, f, hard))
      keys.push_back(code(f.dotted()));
  }
  return out + "\n(soft), (hard): read for that surface only. A hard surface (`surface: hard`) takes only " +
         joined(keys, " and ") + " besides its name and free text; to the soil-shear models it is a soil of no cohesion " +
         "and a friction angle of atan(mu).\n";
}

std::string tyre_key_table() { return table(tyre::kTyreSpecFields, tyre::TyreSpec{}); }

std::string tractor_key_table() { return table(vehicle::kTractorSpecFields, vehicle::TractorSpec{}); }

std::string implement_key_table() { return table(vehicle::kImplementSpecFields, vehicle::ImplementSpec{}); }
std::string trailer_key_table() { return table(vehicle::kTrailerSpecFields, vehicle::TrailerSpec{}); }

std::string scenario_key_table() { return table(kScenarioFields, Scenario{}); }

std::string study_key_table() { return table(kStudyFields, Study{}); }

std::string key_table_begin(std::string_view kind) {
  for (const Kind& k : kKinds)
    if (k.name == kind)
      return "<!-- generated key table: " + std::string(kind) + " (from " + std::string(k.list) +
             "; build/bin/offroad-key-tables docs/scenarios.md rewrites it) -->";
  throw std::invalid_argument("no key table of kind '" + std::string(kind) + "'");
}

std::string with_fresh_key_tables(std::string_view markdown) {
  std::string out(markdown);
  for (const Kind& k : kKinds) {
    const std::string begin = key_table_begin(k.name) + "\n";
    const std::size_t at = out.find(begin);
    if (at == std::string::npos) continue;
    const std::size_t body = at + begin.size();
    const std::size_t end = out.find(kKeyTableEnd, body);
    if (end == std::string::npos)
      throw std::runtime_error("the " + std::string(k.name) + " key table has no line '" + std::string(kKeyTableEnd) + "'");
    out.replace(body, end - body, k.table());
  }
  return out;
}

}  // namespace offroad::scenarios
