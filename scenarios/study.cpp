#include "scenarios/study.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "scenarios/gnuplot.h"
#include "scenarios/output_file.h"
#include "scenarios/parameter_files.h"
#include "scenarios/scenario_file.h"
#include "scenarios/tractor_file.h"
#include "scenarios/units.h"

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

[[noreturn]] void fail_at(const std::string& where, const std::string& key, const std::string& value, const std::string& rule) {
  throw InputError(where + ": error: " + echo(key) + " = '" + echo(value) + "': " + rule);
}

std::string joined(const std::vector<std::string>& items, const std::string& separator = ", ") {
  std::string out;
  for (const std::string& s : items) {
    if (!out.empty()) out += separator;
    out += s;
  }
  return out;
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

// Shortest text that reads back as the same double: results can be compared, merged and re-read
// without loss, and a value prints the same wherever it was computed.
std::string number_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// CSV (RFC 4180): a field with a comma, a quote, a line break or outer spaces is quoted.
std::string csv_field(const std::string& text) {
  const bool quote = text.find_first_of(",\"\n\r") != std::string::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!quote) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    line += csv_field(fields[i]);
  }
  return line + "\n";
}

struct CsvRecord {
  std::vector<std::string> fields;
  std::vector<int> columns;  // where each field starts in its line, 1-based
  int line = 0;              // where the record starts, 1-based
  bool ended = true;         // a line end follows the record (the writer ends every row with one)
};

std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& path) {
  std::vector<CsvRecord> records;
  CsvRecord rec;
  std::string field;
  bool quoted = false, field_started = false;
  int line = 1;
  rec.line = 1;
  int column = 1;  // of the field being read
  std::size_t line_start = 0;
  auto end_field = [&] {
    rec.fields.push_back(std::move(field));
    rec.columns.push_back(column);
    field.clear();
    field_started = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"' && !field_started) {
      quoted = field_started = true;
    } else if (c == ',') {
      end_field();
      column = static_cast<int>(i - line_start) + 2;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      end_field();
      records.push_back(std::move(rec));
      rec = CsvRecord{};
      rec.line = ++line;
      column = 1;
      line_start = i + 1;
    } else {
      field += c;
      field_started = true;
    }
  }
  if (quoted) throw InputError(path + ":" + std::to_string(line) + ": error: a quoted field is not closed");
  if (field_started || !rec.fields.empty()) {
    end_field();
    rec.ended = false;
    records.push_back(std::move(rec));
  }
  return records;
}

// Messages of load_scenario and the parameter files name an override as the option that gave
// it ("--set inputs.drawbar_pull: error: ..."); in a study it came from the study file, so the
// message names that position instead.
std::string relocate(const std::string& message, const std::vector<StudySetting>& settings) {
  if (starts_with(message, "--set ")) {
    const std::size_t colon = message.find(": error: ");
    if (colon != std::string::npos) {
      const std::string label = message.substr(6, colon - 6);
      for (const StudySetting& s : settings) {
        if (s.key != label && !starts_with(s.key, label + ".")) continue;
        std::string rest = message.substr(colon + 9);
        // The tractor file's reader names its keys without the "tractor." that routed them there.
        if (starts_with(label, "tractor.") && starts_with(rest, label.substr(8) + " = ")) rest = "tractor." + rest;
        return s.where + ": error: " + rest;
      }
    }
  }
  if (starts_with(message, "offroad: error: --set ")) {  // apply_overrides: a key below a value
    const std::size_t colon = message.find(": ", 22);
    const std::string label = message.substr(22, colon == std::string::npos ? std::string::npos : colon - 22);
    for (const StudySetting& s : settings)
      if (s.key == label && colon != std::string::npos)
        return s.where + ": error: " + s.key + " = '" + s.value + "': " + message.substr(colon + 2);
  }
  // Names that the parameter files did not find: the soil, the tractor, a tyre.
  const std::pair<const char*, const char*> named[] = {{"soil", "terrain.soil"},
                                                       {"tractor", "tractor"},
                                                       {"tyre", "tractor.front.tyre"},
                                                       {"tyre", "tractor.rear.tyre"}};
  for (const auto& [kind, key] : named) {
    const std::string prefix = std::string("offroad: error: --") + kind + " = '";
    if (!starts_with(message, prefix)) continue;
    const std::size_t close = message.find("': ", prefix.size());
    if (close == std::string::npos) continue;
    const std::string value = message.substr(prefix.size(), close - prefix.size());
    for (const StudySetting& s : settings)
      if (s.key == key && s.value == value)
        return s.where + ": error: " + s.key + " = '" + value + "': " + message.substr(close + 3);
  }
  return message;
}

std::string scalar_of(const YAML::Node& node, const std::string& where, const std::string& key) {
  if (!node.IsScalar()) fail_at(where, key, show(node), "must be a single value");
  return node.Scalar();
}

}  // namespace

const std::vector<std::string>& known_metrics() {
  static const std::vector<std::string> names = {
      "end_time_s", "distance_m", "final_x_m", "final_y_m", "final_heading_rad", "lateral_drift_m",
      "peak_lateral_acceleration_mps2", "peak_yaw_rate_radps", "max_roll_rad", "max_pitch_rad", "min_wheel_load_N",
      "max_load_transfer_ratio", "cones_hit", "max_path_deviation_m", "rms_path_deviation_m",
      "second_half_crab_angle_rad", "second_half_steer_rad", "second_half_speed_mps", "second_half_yaw_rate_radps",
      "second_half_rear_slip", "stalled", "stall_time_s", "stall_steer_rad", "stall_front_left_slip_angle_rad",
      "stall_front_right_slip_angle_rad", "stall_rear_slip"};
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
  if (!root.IsMap()) throw InputError(path + ":1:1: error: expected a mapping of keys at the top level");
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
  st.name = r.required_text("name");
  if (!is_file_name(st.name)) r.fail("name", st.name, std::string(kFileNameRule) + " (it names the plot file)");
  st.description = r.text("description", "");
  const std::string scenario = r.required_text("scenario");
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
    plot.x = p.required_text("x");
    if (!is_grid_key(plot.x)) p.fail("x", plot.x, "must be a grid key (" + joined(grid_keys) + ")");
    plot.y = p.required_text("y");
    if (std::find(st.metrics.begin(), st.metrics.end(), plot.y) == st.metrics.end())
      p.fail("y", plot.y, "must be a metric of the results (" + joined(st.metrics) + ")");
    plot.series = p.text("series", "");
    if (!plot.series.empty() && (!is_grid_key(plot.series) || plot.series == plot.x))
      p.fail("series", plot.series, "must be a grid key other than plot.x (" + joined(grid_keys) + ")");
    for (const StudyParameter& g : st.grid)
      if (g.key != plot.x && g.key != plot.series && g.values.size() > 1)
        p.fail(plot.series.empty() ? "x" : "series", plot.series.empty() ? plot.x : plot.series,
               "grid key '" + g.key + "' has " + std::to_string(g.values.size()) +
                   " values: the plot draws one line per value of plot.series; name it as the series or give it one value");
    plot.title = p.text("title", st.name + ": " + plot.y + " against " + plot.x);
    plot.x_label = p.text("x_label", "");
    plot.y_label = p.text("y_label", "");
    plot.y_unit = p.text("y_unit", "");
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

std::vector<Scenario> validate_cases(const Study& st, const std::vector<std::size_t>& numbers) {
  std::vector<Scenario> scenarios;
  scenarios.reserve(numbers.size());
  std::set<std::string> soils_ok;     // names already loaded without error
  std::set<std::string> tractors_ok;  // tractor name and overrides already loaded
  for (const std::size_t n : numbers) {
    const std::vector<StudySetting> settings = st.case_settings(n);
    std::vector<Override> overrides;
    for (const StudySetting& s : settings) overrides.push_back({s.key, s.value});
    try {
      Scenario sc = load_scenario(st.scenario_path, overrides);
      std::vector<std::string> soils{sc.terrain.soil};
      for (const ZoneSpec& z : sc.terrain.zones) soils.push_back(z.soil);
      for (const std::string& soil : soils) {
        if (soils_ok.count(soil)) continue;
        load_soil(soil);
        soils_ok.insert(soil);
      }
      std::string tractor_key = sc.tractor;
      for (const Override& o : sc.tractor_overrides) tractor_key += "\n" + o.path + "=" + o.value;
      if (!tractors_ok.count(tractor_key)) {
        load_tractor_with_tyres(sc.tractor, sc.tractor_overrides);
        tractors_ok.insert(tractor_key);
      }
      scenarios.push_back(std::move(sc));
    } catch (const InputError& e) {
      throw InputError(relocate(e.what(), settings));
    }
  }
  return scenarios;
}

Shard parse_shard(std::string_view text) {
  const std::string rule =
      "': must be I/N, whole numbers with 1 <= I <= N (shard I runs cases I, I+N, I+2N, ...), e.g. --shard 2/3";
  const std::size_t slash = text.find('/');
  Shard s;
  auto whole = [](std::string_view t, int& out) {
    if (t.empty() || t.size() > 6 || t.find_first_not_of("0123456789") != std::string_view::npos) return false;
    out = std::atoi(std::string(t).c_str());
    return true;
  };
  if (slash == std::string_view::npos || !whole(text.substr(0, slash), s.index) || !whole(text.substr(slash + 1), s.count) ||
      s.index < 1 || s.count < 1 || s.index > s.count)
    throw InputError("offroad: error: --shard = '" + std::string(text) + rule);
  return s;
}

std::vector<std::size_t> shard_cases(std::size_t case_count, const Shard& shard) {
  std::vector<std::size_t> numbers;
  for (std::size_t n = static_cast<std::size_t>(shard.index); n <= case_count; n += static_cast<std::size_t>(shard.count))
    numbers.push_back(n);
  return numbers;
}

ResultRow result_row(const Study& st, std::size_t number, const RunSummary& summary) {
  ResultRow row;
  row.number = number;
  row.values = st.case_values(number);
  row.stop_reason = summary.stop_reason;
  for (const std::string& name : st.metrics) {
    std::string cell;
    for (const auto& [k, v] : summary.metrics)
      if (k == name) cell = number_text(v);
    row.metrics.push_back(std::move(cell));
  }
  return row;
}

std::vector<RunSummary> run_cases(const std::vector<Scenario>& scenarios, const std::vector<std::size_t>& numbers,
                                  const RunCasesOptions& o) {
  const std::size_t n = scenarios.size();
  std::vector<RunSummary> summaries(n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  // Each worker takes the next case; a case's result goes to its own slot, so the order of
  // completion does not matter.
  auto worker = [&] {
    while (!failed.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) break;
      RunOptions options;  // no out_dir: the case writes nothing
      options.plots = false;
      options.interrupt = o.interrupt;
      if (!o.runs_dir.empty()) {
        char name[32];
        std::snprintf(name, sizeof name, "case-%04zu", numbers.at(i));
        options.out_dir = (fs::path(o.runs_dir) / name).string();
      }
      try {
        summaries[i] = run_scenario(scenarios[i], options);
      } catch (...) {
        errors[i] = std::current_exception();
        failed.store(true);
      }
      const std::size_t count = done.fetch_add(1) + 1;
      if (o.on_done) o.on_done(count);
    }
  };
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(o.jobs, 1)), std::max<std::size_t>(n, 1));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (std::size_t i = 0; i < n; ++i) {
    if (!errors[i]) continue;
    try {
      std::rethrow_exception(errors[i]);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw std::runtime_error("case " + std::to_string(numbers.at(i)) + ": " + e.what());
    }
  }
  return summaries;
}

std::string results_header(const Study& st) {
  std::vector<std::string> columns{"case"};
  for (const StudyParameter& p : st.grid) columns.push_back(p.key);
  columns.push_back("stop_reason");
  columns.insert(columns.end(), st.metrics.begin(), st.metrics.end());
  return csv_line(columns);
}

std::string results_csv(const Study& st, const std::vector<ResultRow>& rows) {
  std::string text = results_header(st);
  for (const ResultRow& r : rows) {
    std::vector<std::string> fields{std::to_string(r.number)};
    fields.insert(fields.end(), r.values.begin(), r.values.end());
    fields.push_back(r.stop_reason);
    fields.insert(fields.end(), r.metrics.begin(), r.metrics.end());
    text += csv_line(fields);
  }
  return text;
}

namespace {

// Every cell past the grid values of a shard's row: the stop reason is one a run gives, each metric
// is empty or a number as results_csv writes it, and the row ends with a line end (a shard cut
// inside its last number would otherwise pass as a shorter number).
void check_result_cells(const Study& st, const std::string& path, const CsvRecord& rec) {
  const std::size_t keys = st.grid.size();
  auto at = [&](std::size_t i) { return path + ":" + std::to_string(rec.line) + ":" + std::to_string(rec.columns[i]); };
  static const std::vector<std::string> reasons = {"end of time", "stall",    "rollover",         "off course",
                                                   "cone hit",    "interrupted", "numerical trouble"};
  if (!rec.ended)
    fail_at(at(rec.fields.size() - 1), st.metrics.empty() ? "stop_reason" : st.metrics.back(),
            rec.fields.back(), "the file ends inside its last row (no line end): the shard is cut; run it again");
  const std::string& reason = rec.fields[1 + keys];
  if (std::find(reasons.begin(), reasons.end(), reason) == reasons.end())
    fail_at(at(1 + keys), "stop_reason", reason, "must be a stop reason of a run (" + joined(reasons) + ")");
  for (std::size_t m = 0; m < st.metrics.size(); ++m) {
    const std::size_t i = 2 + keys + m;
    const std::string& cell = rec.fields[i];
    if (cell.empty()) continue;
    double v = 0.0;
    const auto parsed = std::from_chars(cell.data(), cell.data() + cell.size(), v);
    if (parsed.ec != std::errc() || parsed.ptr != cell.data() + cell.size() || number_text(v) != cell)
      fail_at(at(i), st.metrics[m], cell, "must be empty or a number as offroad sweep writes it");
  }
}

}  // namespace

std::vector<ReadRow> read_results_csv(const Study& st, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": error: cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::vector<CsvRecord> records = parse_csv(buffer.str(), path);
  const std::string header = results_header(st);
  const std::string header_text = header.substr(0, header.size() - 1);
  if (records.empty())
    throw InputError(path + ":1: error: empty file, expected the results of study '" + st.name + "' (" + header_text + ")");
  const std::string got = csv_line(records[0].fields);
  if (got != header)
    throw InputError(path + ":1: error: header = '" + got.substr(0, got.size() - 1) + "': not the results of study '" +
                     st.name + "' (" + header_text + ")");
  const std::size_t columns = records[0].fields.size();
  const std::size_t keys = st.grid.size();
  std::vector<ReadRow> rows;
  for (std::size_t r = 1; r < records.size(); ++r) {
    const CsvRecord& rec = records[r];
    const std::string at = path + ":" + std::to_string(rec.line);
    if (rec.fields.size() == 1 && rec.fields[0].empty()) continue;  // a blank line
    if (rec.fields.size() != columns)
      throw InputError(at + ": error: row has " + std::to_string(rec.fields.size()) + " cells, the header " +
                       std::to_string(columns));
    const std::string& number_text = rec.fields[0];
    std::size_t number = 0;
    const auto parsed = std::from_chars(number_text.data(), number_text.data() + number_text.size(), number);
    if (parsed.ec != std::errc() || parsed.ptr != number_text.data() + number_text.size() || number < 1 ||
        number > st.case_count())
      fail_at(at, "case", number_text,
              "must be a case number of study '" + st.name + "', 1 to " + std::to_string(st.case_count()));
    ReadRow read;
    read.line = rec.line;
    read.row.number = number;
    read.row.values.assign(rec.fields.begin() + 1, rec.fields.begin() + 1 + static_cast<std::ptrdiff_t>(keys));
    const std::vector<std::string> expected = st.case_values(number);
    for (std::size_t k = 0; k < keys; ++k)
      if (read.row.values[k] != expected[k])
        fail_at(at, "case", number_text,
                st.grid[k].key + " = '" + read.row.values[k] + "' is not case " + number_text + " of study '" + st.name +
                    "' (" + st.grid[k].key + " = '" + expected[k] + "'); were the cases run from another study file?");
    read.row.stop_reason = rec.fields[1 + keys];
    read.row.metrics.assign(rec.fields.begin() + 2 + static_cast<std::ptrdiff_t>(keys), rec.fields.end());
    check_result_cells(st, path, rec);
    rows.push_back(std::move(read));
  }
  return rows;
}

std::string study_plot_script(const Study& st, const std::vector<ResultRow>& rows) {
  const StudyPlot& plot = st.plot;
  std::size_t xk = 0, sk = st.grid.size();
  for (std::size_t k = 0; k < st.grid.size(); ++k) {
    if (st.grid[k].key == plot.x) xk = k;
    if (st.grid[k].key == plot.series) sk = k;
  }
  const std::size_t yk =
      static_cast<std::size_t>(std::find(st.metrics.begin(), st.metrics.end(), plot.y) - st.metrics.begin());
  const StudyParameter& xp = st.grid[xk];

  // x: numbers in the unit they are written in when all share one ("6 kN", "7 kN": kN), else SI;
  // values that are not numbers (soil names) are categories at 0, 1, 2, ... in grid order.
  std::vector<double> x_of(xp.values.size());
  bool numeric = true;
  std::string unit_text;
  bool one_unit = true;
  for (std::size_t i = 0; i < xp.values.size() && numeric; ++i) {
    try {
      const Quantity q = parse_quantity(xp.values[i]);
      const char* begin = xp.values[i].c_str();
      char* end = nullptr;
      std::strtod(begin, &end);
      std::string unit(end);
      unit.erase(0, unit.find_first_not_of(' '));
      if (i == 0) unit_text = unit;
      one_unit = one_unit && unit == unit_text;
      x_of[i] = q.value;
    } catch (const UnitError&) {
      numeric = false;
    }
  }
  std::string x_label = plot.x;
  if (numeric && one_unit && !unit_text.empty()) {
    const double factor = parse_quantity("1 " + unit_text).unit_factor;
    for (double& v : x_of) v /= factor;
    x_label += " (" + unit_text + ")";
  } else if (!numeric) {
    for (std::size_t i = 0; i < x_of.size(); ++i) x_of[i] = static_cast<double>(i);
  } else if (!one_unit) {
    x_label += " (SI)";
  }

  std::vector<std::string> series_values{""};
  if (sk < st.grid.size()) series_values = st.grid[sk].values;
  std::ostringstream s;
  s.precision(17);
  s << "set terminal pngcairo size 1000,700 enhanced font 'Sans,10'\nset output @OUTPUT@\nset grid\n"
    << "set key outside right top box opaque\n"
    << "set title " << gnuplot_text(plot.title) << "\n"
    << "set xlabel " << gnuplot_text(plot.x_label.empty() ? x_label : plot.x_label) << "\n"
    << "set ylabel "
    << gnuplot_text(plot.y_label.empty() ? plot.y + (plot.y_unit.empty() ? "" : " (" + plot.y_unit + ")") : plot.y_label)
    << "\n";
  if (!numeric) {
    s << "set xtics (";
    for (std::size_t i = 0; i < xp.values.size(); ++i) s << (i ? ", " : "") << gnuplot_text(xp.values[i]) << " " << i;
    s << ")\nset offsets 0.25, 0.25, 0, 0\n";
  }
  bool any_y = false;
  std::ostringstream blocks;
  blocks.precision(17);
  for (std::size_t v = 0; v < series_values.size(); ++v) {
    // One block per line, points in increasing x; an absent value is NaN, a gap in the line.
    std::vector<std::pair<double, std::string>> points;
    for (const ResultRow& r : rows) {
      if (sk < st.grid.size() && r.values[sk] != series_values[v]) continue;
      const std::size_t xi =
          static_cast<std::size_t>(std::find(xp.values.begin(), xp.values.end(), r.values[xk]) - xp.values.begin());
      const std::string& cell = r.metrics[yk];
      std::string y = "NaN";
      if (!cell.empty()) {
        any_y = true;
        std::ostringstream yv;
        yv.precision(17);
        yv << std::strtod(cell.c_str(), nullptr) / plot.y_unit_si;
        y = yv.str();
      }
      points.push_back({x_of[xi], y});
    }
    std::stable_sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    blocks << "$S" << v << " << EOD\n";
    for (const auto& [x, y] : points) blocks << x << " " << y << "\n";
    blocks << "EOD\n";
  }
  if (!any_y) {
    // gnuplot refuses a plot without a single point unless both ranges are fixed: draw the empty
    // frame and say why it is empty.
    const auto [lo, hi] = std::minmax_element(x_of.begin(), x_of.end());
    const double pad = *hi > *lo ? 0.0 : 1.0;
    s << "set xrange [" << (numeric ? *lo - pad : -0.5) << ":" << (numeric ? *hi + pad : *hi + 0.5) << "]\n"
      << "set yrange [0:1]\nunset key\nset label 1 " << gnuplot_text("no case reports " + plot.y) << " at graph 0.5, 0.5 center\n";
  }
  s << blocks.str() << "plot ";
  for (std::size_t v = 0; v < series_values.size(); ++v) {
    s << (v ? ", " : "") << "$S" << v << " using 1:2 with linespoints lw 2 pt 7 title "
      << (series_values[v].empty() ? std::string("''") : gnuplot_text(series_values[v]));
  }
  s << "\n";
  return s.str();
}

}  // namespace offroad::scenarios
