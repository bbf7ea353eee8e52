#include "scenarios/spec/study_file.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "scenarios/io/output_file.h"
#include "scenarios/spec/run_metrics.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/spec/compiled_scenario.h"
#include "scenarios/spec/field_reader.h"
#include "scenarios/spec/scenario_file.h"
#include "scenarios/spec/study_fields.h"
#include "scenarios/spec/tractor_file.h"
#include "scenarios/io/units.h"

namespace offroad::scenarios {

namespace fs = std::filesystem;

namespace {

// A grid of more cases than this is a typing mistake rather than a study: `check` loads every case
// before anything runs. Computed from the list lengths before any case is expanded.
constexpr std::size_t kMaxCases = 100000;

std::string position(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string show(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(empty)";
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) return node.size() == 0 ? "(empty list)" : "(a list)";
  return "(a mapping)";
}

bool starts_with(std::string_view text, std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; }

// The dimension a metric's name gives by its unit suffix (docs/scenarios.md names them so).
Dimension metric_dimension(std::string_view name) {
  auto ends = [&](std::string_view suffix) {
    return name.size() > suffix.size() && name.substr(name.size() - suffix.size()) == suffix;
  };
  if (ends("_radps")) return Dimension{0, 0, -1, 1};
  if (ends("_rad")) return dim::angle;
  if (ends("_mps2")) return Dimension{0, 1, -2, 0};
  if (ends("_mps")) return dim::speed;
  if (ends("_N")) return dim::force;
  if (ends("_m")) return dim::length;
  if (ends("_s")) return dim::time;
  return dim::none;
}

// Errors of the scenario and the files it names place a value that an override gave at the
// override ("--set inputs.drawbar_pull"); in a study it came from the study file, so the error
// moves to that position. The tractor file's reader names its keys without the "tractor." that
// routed them there (the trailer file's likewise without "trailer."); the moved error names the key as
// the study file wrote it.
InputError relocated(const InputError& e, const std::vector<StudySetting>& settings) {
  if (starts_with(e.where(), "--set ")) {
    const std::string label = e.where().substr(6);
    for (const StudySetting& s : settings) {
      if (s.key != label && !starts_with(s.key, label + ".")) continue;
      const bool file_key = (starts_with(label, "tractor.") || starts_with(label, "trailer.")) && e.key() == label.substr(8);
      return e.moved_to(s.where, file_key ? std::optional<std::string>(label) : std::nullopt);
    }
  }
  return e;
}

std::string scalar_of(const YAML::Node& node, const std::string& where, const std::string& key) {
  if (!node.IsScalar()) fail_at(where, key, show(node), "must be a single value");
  return node.Scalar();
}

}  // namespace

const std::vector<std::string>& known_metrics() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all(kRunMetrics.begin(), kRunMetrics.end());
    all.insert(all.end(), kStallMetrics.begin(), kStallMetrics.end());
    all.insert(all.end(), kTiltTableMetrics.begin(), kTiltTableMetrics.end());
    return all;
  }();
  return names;
}

std::size_t Study::case_count() const {
  std::size_t n = 1;
  for (const StudyParameter& p : grid) n *= p.values.size();
  return n;
}

std::vector<std::string> Study::case_values(std::size_t number) const {
  std::vector<std::string> values(grid.size());
  std::size_t rest = number - 1;
  for (std::size_t k = grid.size(); k-- > 0;) {  // the last key varies fastest
    values[k] = grid[k].values[rest % grid[k].values.size()];
    rest /= grid[k].values.size();
  }
  return values;
}

std::vector<StudySetting> Study::case_settings(std::size_t number) const {
  std::vector<StudySetting> settings = set;
  std::size_t rest = number - 1;
  std::vector<StudySetting> from_grid(grid.size());
  for (std::size_t k = grid.size(); k-- > 0;) {
    const std::size_t i = rest % grid[k].values.size();
    from_grid[k] = {grid[k].key, grid[k].values[i], grid[k].where[i]};
    rest /= grid[k].values.size();
  }
  settings.insert(settings.end(), from_grid.begin(), from_grid.end());
  return settings;
}

Study load_study(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (!root.IsMap()) throw InputError(path + ":1:1", "expected a mapping of keys at the top level");
  // Unknown keys first: a misspelt `grid` should be named as such, not reported missing.
  const std::vector<std::string> keys = {"description", "grid", "kind", "metrics", "name", "plot", "scenario", "set"};
  for (const auto& kv : root) {
    const std::string& key = kv.first.Scalar();
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      fail_at(position(path, kv.first), key, show(kv.second), "unknown key (known: " + joined(keys) + ")");
  }
  MapReader r(root, path);
  if (!r.has("kind")) r.fail("kind", "(missing)", "required key: study");
  r.choice("kind", {"study"}, "study");

  Study st;
  st.file = path;
  read_listed_field(r, kStudyFields, "name", st);
  if (!is_file_name(st.name)) r.fail("name", st.name, std::string(kFileNameRule) + " (it names the plot file)");
  read_listed_field(r, kStudyFields, "description", st);
  read_listed_field(r, kStudyFields, "scenario", st);
  const std::string scenario = st.scenario_path;
  const fs::path folder = fs::path(path).parent_path();
  st.scenario_path = fs::path(scenario).is_absolute() || folder.empty() ? scenario : (folder / scenario).string();
  std::error_code ec;
  if (!fs::is_regular_file(st.scenario_path, ec))
    r.fail("scenario", scenario, "no such file '" + st.scenario_path + "' (a path relative to the study file)");

  std::set<std::string> given;  // keys of `set` and `grid`, each in one place only
  r.section("set");             // checks that it is a mapping
  if (const YAML::Node set = root["set"]; set.IsDefined() && set.IsMap()) {
    for (const auto& kv : set) {
      const std::string key = kv.first.Scalar();
      const std::string where = position(path, kv.second);
      const std::string value = scalar_of(kv.second, where, "set." + key);
      if (!given.insert(key).second) fail_at(position(path, kv.first), "set." + key, value, "given twice");
      st.set.push_back({key, value, where});
    }
  }

  if (!r.has("grid")) r.fail("grid", "(missing)", "required key, a mapping of scenario keys to lists of values");
  r.section("grid");
  for (const auto& kv : root["grid"]) {
    const std::string key = kv.first.Scalar();
    const std::string name = "grid." + key;
    const YAML::Node& list = kv.second;
    if (!list.IsSequence()) fail_at(position(path, list), name, show(list), "must be a list of values, e.g. [6 kN, 7 kN]");
    if (list.size() == 0) fail_at(position(path, list), name, show(list), "must have at least one value");
    if (!given.insert(key).second)
      fail_at(position(path, kv.first), name, show(list), "given twice (in grid, or in grid and set)");
    StudyParameter p;
    p.key = key;
    std::set<std::string> seen;  // a set, not a scan of the values: lists may hold kMaxListItems
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string where = position(path, list[i]);
      const std::string value = scalar_of(list[i], where, name + "[" + std::to_string(i) + "]");
      if (!seen.insert(value).second)
        fail_at(where, name + "[" + std::to_string(i) + "]", value, "given twice in this list");
      p.values.push_back(value);
      p.where.push_back(where);
    }
    st.grid.push_back(std::move(p));
  }
  if (st.grid.empty()) r.fail("grid", "(empty)", "needs at least one key with a list of values");
  std::size_t cases = 1;
  for (const StudyParameter& p : st.grid) {
    cases *= p.values.size();
    if (cases > kMaxCases) r.fail("grid", std::to_string(st.grid.size()) + " keys", "more than " + std::to_string(kMaxCases) + " cases");
  }

  if (r.has("metrics")) {
    const YAML::Node list = root["metrics"];
    if (!list.IsSequence() || list.size() == 0)
      fail_at(position(path, list), "metrics", show(list), "must be a list of metric names (default: all of them)");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = "metrics[" + std::to_string(i) + "]";
      const std::string name = scalar_of(list[i], position(path, list[i]), key);
      const auto& known = known_metrics();
      if (std::find(known.begin(), known.end(), name) == known.end())
        fail_at(position(path, list[i]), key, name, "unknown metric (known: " + joined(known) + ")");
      if (std::find(st.metrics.begin(), st.metrics.end(), name) != st.metrics.end())
        fail_at(position(path, list[i]), key, name, "given twice");
      st.metrics.push_back(name);
    }
  } else {
    st.metrics = known_metrics();
  }

  MapReader p = r.section("plot");
  if (r.has("plot")) {
    StudyPlot& plot = st.plot;
    plot.enabled = true;
    std::vector<std::string> grid_keys;
    for (const StudyParameter& g : st.grid) grid_keys.push_back(g.key);
    auto is_grid_key = [&](const std::string& k) { return std::find(grid_keys.begin(), grid_keys.end(), k) != grid_keys.end(); };
    read_listed_field(p, kStudyFields, "plot.x", st);
    if (!is_grid_key(plot.x)) p.fail("x", plot.x, "must be a grid key (" + joined(grid_keys) + ")");
    read_listed_field(p, kStudyFields, "plot.y", st);
    if (std::find(st.metrics.begin(), st.metrics.end(), plot.y) == st.metrics.end())
      p.fail("y", plot.y, "must be a metric of the results (" + joined(st.metrics) + ")");
    read_listed_field(p, kStudyFields, "plot.series", st);
    if (!plot.series.empty() && (!is_grid_key(plot.series) || plot.series == plot.x))
      p.fail("series", plot.series, "must be a grid key other than plot.x (" + joined(grid_keys) + ")");
    for (const StudyParameter& g : st.grid)
      if (g.key != plot.x && g.key != plot.series && g.values.size() > 1)
        p.fail(plot.series.empty() ? "x" : "series", plot.series.empty() ? plot.x : plot.series,
               "grid key '" + g.key + "' has " + std::to_string(g.values.size()) +
                   " values: the plot draws one line per value of plot.series; name it as the series or give it one value");
    plot.title = st.name + ": " + plot.y + " against " + plot.x;  // the title's default
    for (const char* key : {"title", "x_label", "y_label", "y_unit"}) read_listed_field(p, kStudyFields, std::string("plot.") + key, st);
    if (!plot.y_unit.empty()) {
      const Dimension d = metric_dimension(plot.y);
      Quantity q;
      try {
        q = parse_quantity("1 " + plot.y_unit);
      } catch (const UnitError& e) {
        p.fail("y_unit", plot.y_unit, e.what());
      }
      if (q.bare || !(q.dimension == d))
        p.fail("y_unit", plot.y_unit, "must be a unit of " + describe(d) + ", as " + plot.y + " is");
      plot.y_unit_si = q.unit_factor;
    }
  }
  p.finish();
  return st;
}

std::vector<CompiledScenario> compile_cases(const Study& st, const std::vector<std::size_t>& numbers) {
  std::vector<CompiledScenario> cases;
  cases.reserve(numbers.size());
  CompileCache cache;  // each soil, tractor and heightfield read once, each tractor dry-built once
  for (const std::size_t n : numbers) {
    const std::vector<StudySetting> settings = st.case_settings(n);
    std::vector<Override> overrides;
    for (const StudySetting& s : settings) overrides.push_back({s.key, s.value});
    try {
      cases.push_back(compile_scenario(st.scenario_path, overrides, &cache));
    } catch (const InputError& e) {
      throw relocated(e, settings);
    }
  }
  return cases;
}

}  // namespace offroad::scenarios
