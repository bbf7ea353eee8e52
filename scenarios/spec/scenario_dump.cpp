#include "scenarios/spec/scenario_dump.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <map>

#include "scenarios/io/version.h"
#include "scenarios/io/yaml_writer.h"
#include "scenarios/spec/compiled_scenario.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/spec/scenario_fields.h"
#include "scenarios/spec/scenario_file.h"

namespace offroad::scenarios {

namespace {

// The mapping at a dotted section path below `root`, made when absent; `root` itself for "".
YAML::Node section_node(YAML::Node root, std::string_view section) {
  YAML::Node node;
  node.reset(root);
  while (!section.empty()) {
    const auto dot = section.find('.');
    const std::string key(section.substr(0, dot));
    YAML::Node next = node[key];
    if (!next.IsDefined() || next.IsNull()) node[key] = YAML::Node(YAML::NodeType::Map);
    YAML::Node made = node[key];
    node.reset(made);
    section = dot == std::string_view::npos ? std::string_view() : section.substr(dot + 1);
  }
  return node;
}

bool has_section(const YAML::Node& root, std::string_view section) {
  YAML::Node node;
  node.reset(root);
  while (!section.empty()) {
    const auto dot = section.find('.');
    const YAML::Node& lookup = node;  // the const operator[], which adds no key
    const YAML::Node next = lookup[std::string(section.substr(0, dot))];
    if (!next.IsDefined() || next.IsNull()) return false;
    node.reset(next);
    section = dot == std::string_view::npos ? std::string_view() : section.substr(dot + 1);
  }
  return true;
}

// A listed field's value in the compiled scenario as the file would write it: a bare SI number
// (the shortest text that reads back to the same double), true/false, a choice's name, text.
std::string value_text(const tyre::Field<Scenario>& f, const Scenario& s) {
  char buf[40];
  switch (f.at.type) {
    case tyre::FieldType::boolean: return f.at.number(s) != 0.0 ? "true" : "false";
    case tyre::FieldType::choice: return std::string(tyre::choice_name_of(f.choices(), f.at.number(s)));
    case tyre::FieldType::text: return f.at.text != nullptr ? f.at.text(s) : "";
    default: {
      const auto r = std::to_chars(buf, buf + sizeof buf, f.at.number(s));  // the shortest text that reads back exactly
      return std::string(buf, r.ptr);
    }
  }
}

// Whether a left-out field is written with its value: not where writing the key would change what
// the file means (a section that turns a rule or a driver on, the off-course rule), nor the keys
// a shape does not read, nor text of no value.
bool fill_in(const tyre::Field<Scenario>& f, const Scenario& s, const YAML::Node& root) {
  const std::string dotted = f.dotted();
  if (f.section == "drivers.speed" || f.section == "drivers.path" || f.section == "stop.stall")
    if (!has_section(root, f.section)) return false;
  if (dotted == "stop.off_course" || dotted == "name" || dotted == "description" || dotted == "tractor") return false;
  if (f.section == "terrain" && (f.key == "file" || f.key == "spacing" || f.key == "z_min" || f.key == "z_max"))
    return s.terrain.shape == TerrainSpec::Shape::heightfield;
  if (f.section == "terrain" && f.key.starts_with("tilt_")) return s.terrain.shape == TerrainSpec::Shape::tilt_table;
  if (f.at.type == tyre::FieldType::text && value_text(f, s).empty()) return false;
  return true;
}

}  // namespace

std::string dump_scenario(const std::string& path, const std::vector<Override>& overrides) {
  const CompiledScenario c = compile_scenario(path, overrides);
  const Scenario& s = c.scenario;
  YAML::Node root = load_yaml_file(path);
  apply_overrides(root, split_scenario_overrides(overrides).own);

  // Names resolved to the files they stand for.
  // The tractor file as the compile read it (its source), not resolved a second time.
  root["tractor"] = std::find_if(c.sources.begin(), c.sources.end(), [](const SourceFile& f) { return f.role == "tractor"; })->path;
  section_node(root, "terrain")["soil"] = absolute_path(resolve_parameter_file(s.terrain.soil, "soil"));
  if (s.terrain.shape == TerrainSpec::Shape::heightfield)
    section_node(root, "terrain")["file"] = absolute_path(s.terrain.heightfield_file);
  // The implements as the compile read them.
  for (const auto& [key, role] : {std::pair{"implement", "implement"}, std::pair{"front_implement", "front implement"}})
    for (const SourceFile& f : c.sources)
      if (f.role == role) {
        root[key] = f.path;
        break;
      }
  if (!s.terrain.zones.empty()) {
    YAML::Node zones = section_node(root, "terrain")["zones"];
    for (std::size_t i = 0; i < s.terrain.zones.size(); ++i)
      zones[i]["soil"] = absolute_path(resolve_parameter_file(s.terrain.zones[i].soil, "soil"));
  }
  if (c.has_trailer())
    root["trailer"] = std::find_if(c.sources.begin(), c.sources.end(), [](const SourceFile& f) { return f.role == "trailer"; })->path;
  // The tractor's (trailer's) overrides in force, each path once with its last value, in the order
  // first set; a tyre named there by its resolved file (a relative path would not resolve from the
  // dump's folder).
  struct Set {
    std::vector<std::string> order;
    std::map<std::string, std::string> last;
  };
  auto in_force = [](const std::vector<Override>& overrides) {
    Set set;
    for (const Override& o : overrides) {
      if (set.last.find(o.path) == set.last.end()) set.order.push_back(o.path);
      set.last[o.path] = o.value;
    }
    return set;
  };
  Set tractor_set = in_force(s.tractor_overrides), trailer_set = in_force(s.trailer_overrides);
  for (const SourceFile& f : c.sources) {
    if (f.role == "front tyre" && tractor_set.last.count("front.tyre")) tractor_set.last["front.tyre"] = f.path;
    if (f.role == "rear tyre" && tractor_set.last.count("rear.tyre")) tractor_set.last["rear.tyre"] = f.path;
    if (f.role == "trailer tyre" && trailer_set.last.count("axle.tyre")) trailer_set.last["axle.tyre"] = f.path;
  }
  // The document again with tractor_set right after tractor (trailer_set after trailer), so that a
  // dump of the dump is the dump.
  YAML::Node ordered(YAML::NodeType::Map);
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (key == "tractor_set" || key == "trailer_set") continue;
    ordered[key] = kv.second;
    const Set* set = key == "tractor" ? &tractor_set : key == "trailer" ? &trailer_set : nullptr;
    if (set != nullptr && !set->order.empty()) {
      YAML::Node node(YAML::NodeType::Map);
      for (const std::string& p : set->order) node[p] = set->last.at(p);
      ordered[key + "_set"] = node;
    }
  }
  root.reset(ordered);
  for (const tyre::Field<Scenario>& f : kScenarioFields.fields) {
    if (has_section(root, f.section) && section_node(root, f.section)[std::string(f.key)].IsDefined()) continue;
    if (!fill_in(f, s, root)) continue;
    section_node(root, f.section)[std::string(f.key)] = value_text(f, s);
  }

  YAML::Emitter out;
  out << root;
  std::string text = "# offroad check --dump: the scenario '" + s.name + "' as a run sees it (offroad " +
                     std::string(program_version()) + ")\n# files read:\n";
  // A path is the user's text: a control character in it must not end the comment line.
  auto in_comment = [](const std::string& t) {
    const std::string q = yaml_quoted(t);  // every line break and control character escaped
    return q.substr(1, q.size() - 2);
  };
  for (const SourceFile& f : c.sources) text += "#   " + f.role + ": " + in_comment(f.path) + " sha256 " + f.sha256 + "\n";
  return text + out.c_str() + "\n";
}

}  // namespace offroad::scenarios
