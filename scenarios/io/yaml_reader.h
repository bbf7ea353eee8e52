// Strict reading of YAML input. Every value is checked once, here, and every mistake becomes one
// line that names where it is (file:line:column, or the --set option that gave it), the key, the
// value and the rule:   soils/x.yaml:4:11: error: cohesion = '-4 kPa': must be >= 0 Pa
// Unknown keys are errors.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "scenarios/io/input_error.h"
#include "scenarios/io/units.h"

namespace offroad::scenarios {


// Throws the one-line message "WHERE: error: KEY = 'VALUE': RULE" (key and value echoed bounded).
[[noreturn]] void fail_at(const std::string& where, const std::string& key, const std::string& value,
                          const std::string& rule);

// "a, b, c": names in a message.
std::string joined(const std::vector<std::string>& items, const std::string& separator = ", ");

// Bounds on input, checked before anything of that size is allocated (docs/scenarios.md, "Limits").
inline constexpr std::size_t kMaxInputFileBytes = 16u << 20;  // 16 MiB: the shipped files are below 10 kB
inline constexpr std::size_t kMaxListItems = 100000;          // items of one YAML list or mapping
inline constexpr std::size_t kMaxFileValues = 1000000;        // values (scalars, lists, mappings) of one file
// The text of an input file: at most kMaxInputFileBytes, valid UTF-8. Throws InputError naming the
// file (and for bad UTF-8 the line and column of the first bad byte).
std::string read_input_file(const std::string& path);

// Reads and parses a YAML file: one document, no key twice in a mapping, lists and the whole file
// within the bounds above. Throws InputError for a missing file, a syntax error or any of these.
YAML::Node load_yaml_file(const std::string& path);
// The same for YAML text in memory (the C interface's documents), named `name` in messages, within
// the same bounds of size and UTF-8.
YAML::Node load_yaml_text(const std::string& text, const std::string& name);

// A "--set PREFIX.KEY.SUBKEY=VALUE" override, split.
struct Override {
  std::string path;   // key path below the prefix, dotted ("spoke.radial_force_max")
  std::string value;  // text as given
  std::string where = "";  // a file position when a file gave it (a scenario's tractor_set); "" for --set
};

// Splits "tyre.contact_width=0.2 m" into prefix "tyre" and {path, value}. Throws InputError.
std::pair<std::string, Override> split_override(std::string_view text);

// An error that names the option "--set PREFIX.PATH" of an override that a file gave (its `where`)
// moves to that file position, its key named as the file wrote it (SECTION.PATH, or PATH when SECTION
// is empty); any other error
// is returned as it is. The last override of a path is the one in force.
InputError at_override_origin(const InputError& e, const std::vector<Override>& overrides, std::string_view prefix,
                              std::string_view section);

// Writes the overrides into the document; their paths are remembered so that errors in them name
// the option instead of a file position.
void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides);

// A value's acceptable range: tyre::Range (the field lists' rules), worded for people here.
struct Rule : tyre::Range {
  constexpr Rule() = default;
  // Implicit, so that a field list's Range is taken wherever a rule is.
  constexpr Rule(const tyre::Range& range) : tyre::Range(range) {}
  std::string text(const Dimension& d) const;  // "must be > 0 Pa", "must be in [0 deg, 90 deg)"
  // Why a value (SI) breaks the rule, in people's units: "1.5 must be in [-1, 1]".
  std::string broken_by(double value_si, const Dimension& d) const;
};

class MapReader {
 public:
  // `map` must be a YAML mapping (or undefined/null for an absent optional section). `key_prefix`
  // is prepended to key names in messages ("spoke." for a nested section); `override_prefix` is
  // the --set prefix ("tyre").
  MapReader(YAML::Node map, std::string file, std::string key_prefix = "", std::string override_prefix = "");

  bool has(std::string_view key) const;

  double quantity(std::string_view key, const Dimension& d, double default_si, const Rule& rule);
  double required_quantity(std::string_view key, const Dimension& d, const Rule& rule);
  std::string text(std::string_view key, std::string_view default_value);
  std::string required_text(std::string_view key);
  bool boolean(std::string_view key, bool default_value);
  std::string choice(std::string_view key, const std::vector<std::string_view>& options, std::string_view default_value);
  int integer(std::string_view key, int default_value, int lo, int hi);

  // A nested mapping; absent gives an empty reader.
  MapReader section(std::string_view key);
  // A list of mappings (e.g. soil zones); absent gives none.
  std::vector<MapReader> sections(std::string_view key);
  // A list of rows of `columns` values each, e.g. points [[x, y], ...] or keyframes [[t, v], ...];
  // column i has dimension dims[i]. Absent gives none.
  std::vector<std::vector<double>> rows(std::string_view key, const std::vector<Dimension>& dims);
  // One row of values, e.g. a point [x, y]; empty when absent.
  std::vector<double> row(std::string_view key, const std::vector<Dimension>& dims);
  bool is_mapping(std::string_view key) const;

  // Throws for the first key that no getter asked for.
  void finish() const;

  // "file:line:column" of a key (or of the map when the key is absent), or "--set PREFIX.KEY".
  std::string where(std::string_view key) const;
  // The key as messages name it, with its section's prefix ("terrain.zones[0].soil").
  std::string key_name(std::string_view key) const { return key_prefix_ + std::string(key); }
  [[noreturn]] void fail(std::string_view key, std::string_view value, std::string_view rule) const;

 private:
  YAML::Node value_node(std::string_view key) const;
  std::string override_label(const std::string& path) const;
  std::string scalar(std::string_view key) const;

  YAML::Node map_;
  std::string file_;
  std::string key_prefix_;
  std::string override_prefix_;
  mutable std::set<std::string, std::less<>> used_;
};

}  // namespace offroad::scenarios
