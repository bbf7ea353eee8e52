#include "scenarios/io/yaml_reader.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

namespace offroad::scenarios {

void fail_at(const std::string& where, const std::string& key, const std::string& value, const std::string& rule) {
  throw InputError(where, key, value, rule);
}

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& s : items) {
    if (!out.empty()) out += separator;
    out += s;
  }
  return out;
}

namespace {

std::string position(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::string show(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(empty)";
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) return "(a list)";
  return "(a mapping)";
}

void check_utf8(std::string_view text, const std::string& path) {
  int line = 1, column = 1;  // column in characters, as YAML positions count them
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence_length(text, i);
    if (n == 0) {
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[i]));
      throw InputError(path + ":" + std::to_string(line) + ":" + std::to_string(column),
                       std::string("invalid UTF-8 (byte ") + byte + "): input files must be UTF-8 text");
    }
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
}

// A pass over the parser's events before the document is built: a second document, a key given
// twice in one mapping, and lists or files beyond the bounds are refused here, before yaml-cpp
// allocates a node for them.
class StructureCheck : public YAML::EventHandler {
 public:
  explicit StructureCheck(std::string path) : path_(std::move(path)) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      throw InputError(position(path_, mark), "a second YAML document: an input file holds one document");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr, "(empty)"); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr, "(an alias)"); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    node(mark, &value, value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, false, "(a list)");
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, true, "(a mapping)");
  }
  void OnMapEnd() override { close(); }

 private:
  struct Container {
    bool is_map = false;
    std::string path;             // dotted key path of this container, as messages name keys
    std::size_t items = 0;        // list items, or mapping entries
    bool expecting_key = true;    // mapping: the next node is a key
    std::string key;              // mapping: the key of the value that comes next
    std::map<std::string, int, std::less<>> keys;  // mapping: each key read so far and its line
    std::string duplicate_at;     // mapping: where the key just read was given again, if it was
    int first_line = 0;           // ... and the line of its first occurrence
  };

  // Every node: a key or value of the enclosing mapping, or an item of the enclosing list.
  // `scalar` is the node's text when it is a scalar; `shown` how a message echoes it.
  std::string enter(const YAML::Mark& mark, const std::string* scalar, const std::string& shown) {
    if (++values_ > kMaxFileValues)
      throw InputError(position(path_, mark),
                       "more than " + std::to_string(kMaxFileValues) + " values in one file (the limit of an input file)");
    if (stack_.empty()) return "";
    Container& c = stack_.back();
    if (!c.is_map) {
      if (++c.items > kMaxListItems) fail_long(mark, c);
      return c.path + "[" + std::to_string(c.items - 1) + "]";
    }
    if (c.expecting_key) {
      c.expecting_key = false;
      if (++c.items > kMaxListItems) fail_long(mark, c);
      c.key = scalar != nullptr ? *scalar : shown;
      c.duplicate_at.clear();
      if (scalar != nullptr) {
        const auto [it, fresh] = c.keys.emplace(*scalar, mark.line + 1);
        if (!fresh) {
          c.duplicate_at = position(path_, mark);
          c.first_line = it->second;
        }
      }
      return "";  // a key is no value of its own
    }
    c.expecting_key = true;
    const std::string key = c.path.empty() ? c.key : c.path + "." + c.key;
    if (!c.duplicate_at.empty())
      throw InputError(c.duplicate_at, key, shown,
                       "given twice in one mapping (first at line " + std::to_string(c.first_line) + ")");
    return key;
  }
  void node(const YAML::Mark& mark, const std::string* scalar, const std::string& shown) { enter(mark, scalar, shown); }
  void open(const YAML::Mark& mark, bool is_map, const std::string& shown) {
    const bool is_key = !stack_.empty() && stack_.back().is_map && stack_.back().expecting_key;
    Container c;
    c.is_map = is_map;
    c.path = is_key ? "(a key)" : enter(mark, nullptr, shown);
    if (is_key) enter(mark, nullptr, shown);
    stack_.push_back(std::move(c));
  }
  void close() { stack_.pop_back(); }
  [[noreturn]] void fail_long(const YAML::Mark& mark, const Container& c) const {
    throw InputError(position(path_, mark), c.path.empty() ? std::string("(the file)") : c.path,
                     c.is_map ? "(a mapping)" : "(a list)",
                     "more than " + std::to_string(kMaxListItems) + (c.is_map ? " keys" : " items") +
                         " (the limit of one list or mapping)");
  }

  std::string path_;
  int documents_ = 0;
  std::size_t values_ = 0;
  std::vector<Container> stack_;
};

}  // namespace

namespace {
void check_input_text(const std::string& text, const std::string& name) {
  if (text.size() > kMaxInputFileBytes)
    throw InputError(name, "more than " + std::to_string(kMaxInputFileBytes) + " bytes (16 MiB, the limit of an input file)");
  check_utf8(text, name);
}

YAML::Node parse_checked_text(const std::string& text, const std::string& name) {
  try {
    std::istringstream events(text);
    YAML::Parser parser(events);
    StructureCheck check(name);
    while (parser.HandleNextDocument(check)) {
    }
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(position(name, e.mark), "YAML syntax: " + e.msg);
  }
}
}  // namespace

std::string read_input_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  // Read one byte more than the limit, so that a file of any kind (a pipe, too) is never read whole.
  std::string text(kMaxInputFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  check_input_text(text, path);
  return text;
}

YAML::Node load_yaml_file(const std::string& path) { return parse_checked_text(read_input_file(path), path); }

YAML::Node load_yaml_text(const std::string& text, const std::string& name) {
  check_input_text(text, name);
  return parse_checked_text(text, name);
}

std::pair<std::string, Override> split_override(std::string_view text) {
  const auto eq = text.find('=');
  const auto dot = text.find('.');
  if (eq == std::string_view::npos || dot == std::string_view::npos || dot > eq || dot == 0 || dot + 1 == eq) {
    throw InputError("offroad", "--set", std::string(text), "must be PREFIX.KEY=VALUE, e.g. soil.cohesion=4kPa");
  }
  return {std::string(text.substr(0, dot)),
          Override{std::string(text.substr(dot + 1, eq - dot - 1)), std::string(text.substr(eq + 1))}};
}

void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides) {
  for (const Override& o : overrides) {
    YAML::Node map;
    map.reset(root);
    std::string_view path = o.path;
    while (true) {
      const auto dot = path.find('.');
      const std::string key(path.substr(0, dot));
      if (dot == std::string_view::npos) {
        map.remove(key);  // a fresh node carries no file position: errors will name the option
        map[key] = o.value;
        break;
      }
      YAML::Node next = map[key];
      if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
        // A file's override (a variant's key, a scenario's tractor_set) is reported where it was written.
        throw InputError(o.where.empty() ? "--set " + o.path : o.where, o.path, o.value,
                         "'" + key + "' holds a value, not a section of keys");
      }
      map.reset(next);  // rebind; yaml-cpp's operator= would overwrite the node's content instead
      path = path.substr(dot + 1);
    }
  }
}

InputError at_override_origin(const InputError& e, const std::vector<Override>& overrides, std::string_view prefix,
                              std::string_view section) {
  for (auto o = overrides.rbegin(); o != overrides.rend(); ++o) {
    if (e.where() != "--set " + std::string(prefix) + "." + o->path) continue;
    if (o->where.empty()) return e;  // the command line's, in force over the file's
    return e.moved_to(o->where, section.empty() ? o->path : std::string(section) + "." + o->path);
  }
  return e;
}

std::string Rule::broken_by(double value_si, const Dimension& d) const {
  return format_for_humans(value_si, d) + " " + text(d);
}

std::string Rule::text(const Dimension& d) const {
  switch (kind) {
    case Kind::any: return "";
    case Kind::positive: return "must be > " + format_for_humans(0.0, d);
    case Kind::non_negative: return "must be >= " + format_for_humans(0.0, d);
    case Kind::range:
      return std::string("must be in ") + (lo_inclusive ? "[" : "(") + format_for_humans(lo, d) + ", " +
             format_for_humans(hi, d) + (hi_inclusive ? "]" : ")");
  }
  return "";
}

MapReader::MapReader(YAML::Node map, std::string file, std::string key_prefix, std::string override_prefix)
    : map_(map), file_(std::move(file)), key_prefix_(std::move(key_prefix)), override_prefix_(std::move(override_prefix)) {}

YAML::Node MapReader::value_node(std::string_view key) const {
  used_.insert(std::string(key));
  if (!map_.IsDefined() || !map_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& const_map = map_;
  return const_map[std::string(key)];
}

bool MapReader::has(std::string_view key) const {
  if (!map_.IsDefined() || !map_.IsMap()) return false;
  const YAML::Node& const_map = map_;
  return const_map[std::string(key)].IsDefined();
}

std::string MapReader::override_label(const std::string& path) const {
  return "--set " + (override_prefix_.empty() ? path : override_prefix_ + "." + path);
}

std::string MapReader::where(std::string_view key) const {
  if (map_.IsDefined() && map_.IsMap()) {
    for (const auto& kv : map_) {
      if (kv.first.Scalar() != key) continue;
      if (kv.second.Mark().is_null()) return override_label(key_prefix_ + std::string(key));
      return position(file_, kv.second.Mark());
    }
    return position(file_, map_.Mark());
  }
  return file_;
}

void MapReader::fail(std::string_view key, std::string_view value, std::string_view rule) const {
  throw InputError(where(key), key_prefix_ + std::string(key), std::string(value), std::string(rule));
}

std::string MapReader::scalar(std::string_view key) const {
  const YAML::Node node = value_node(key);
  if (!node.IsScalar()) fail(key, show(node), "must be a single value");
  return node.Scalar();
}

double MapReader::quantity(std::string_view key, const Dimension& d, double default_si, const Rule& rule) {
  if (!has(key)) {
    used_.insert(std::string(key));
    return default_si;
  }
  const std::string text = scalar(key);
  double v = 0.0;
  try {
    v = parse_si(text, d);
  } catch (const UnitError& e) {
    fail(key, text, std::string(e.what()) + " (a number with an optional unit of " + describe(d) + ")");
  }
  if (!rule.holds(v)) {
    std::string hint;
    if (d == dim::angle && parse_quantity(text).bare) hint = "; a bare number is in radians, write '" + text + " deg' for degrees";
    fail(key, text, rule.text(d) + hint);
  }
  return v;
}

double MapReader::required_quantity(std::string_view key, const Dimension& d, const Rule& rule) {
  if (!has(key)) fail(key, "(missing)", "required key, " + describe(d));
  return quantity(key, d, 0.0, rule);
}

std::string MapReader::text(std::string_view key, std::string_view default_value) {
  if (!has(key)) {
    used_.insert(std::string(key));
    return std::string(default_value);
  }
  return scalar(key);
}

std::string MapReader::required_text(std::string_view key) {
  if (!has(key)) fail(key, "(missing)", "required key");
  return scalar(key);
}

bool MapReader::boolean(std::string_view key, bool default_value) {
  const std::string v = text(key, default_value ? "true" : "false");
  if (v == "true" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "no" || v == "off") return false;
  fail(key, v, "must be true or false");
}

std::string MapReader::choice(std::string_view key, const std::vector<std::string_view>& options,
                              std::string_view default_value) {
  const std::string v = text(key, default_value);
  std::string list;
  for (std::string_view o : options) {
    if (o == v) return v;
    list += (list.empty() ? "" : ", ") + std::string(o);
  }
  fail(key, v, "must be one of " + list);
}

int MapReader::integer(std::string_view key, int default_value, int lo, int hi) {
  const std::string v = text(key, std::to_string(default_value));
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (end == v.c_str() || *end != '\0') fail(key, v, "must be a whole number");
  if (n < lo || n > hi) fail(key, v, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(n);
}

MapReader MapReader::section(std::string_view key) {
  const YAML::Node node = value_node(key);
  if (node.IsDefined() && !node.IsNull() && !node.IsMap()) fail(key, show(node), "must be a mapping of keys");
  return MapReader(node, file_, key_prefix_ + std::string(key) + ".", override_prefix_);
}

bool MapReader::is_mapping(std::string_view key) const {
  if (!has(key)) return false;
  const YAML::Node& const_map = map_;
  return const_map[std::string(key)].IsMap();
}

std::vector<MapReader> MapReader::sections(std::string_view key) {
  const YAML::Node node = value_node(key);
  std::vector<MapReader> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  if (!node.IsSequence()) fail(key, show(node), "must be a list of mappings");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    if (!item.IsMap())
      throw InputError(position(file_, item.Mark()), key_prefix_ + std::string(key) + "[" + std::to_string(i) + "]",
                       show(item), "must be a mapping of keys");
    out.emplace_back(item, file_, key_prefix_ + std::string(key) + "[" + std::to_string(i) + "].", override_prefix_);
  }
  return out;
}

std::vector<double> MapReader::row(std::string_view key, const std::vector<Dimension>& dims) {
  const YAML::Node node = value_node(key);
  std::vector<double> values;
  if (!node.IsDefined() || node.IsNull()) return values;
  if (!node.IsSequence() || node.size() != dims.size())
    fail(key, show(node), "must be a list of " + std::to_string(dims.size()) + " values");
  for (std::size_t k = 0; k < dims.size(); ++k) {
    const YAML::Node v = node[k];
    const std::string at = position(file_, v.Mark());
    const std::string item = key_prefix_ + std::string(key) + "[" + std::to_string(k) + "]";
    if (!v.IsScalar()) throw InputError(at, item, show(v), "must be a number with an optional unit");
    try {
      values.push_back(parse_si(v.Scalar(), dims[k]));
    } catch (const UnitError& e) {
      throw InputError(at, item, v.Scalar(),
                       std::string(e.what()) + " (a number with an optional unit of " + describe(dims[k]) + ")");
    }
  }
  return values;
}

std::vector<std::vector<double>> MapReader::rows(std::string_view key, const std::vector<Dimension>& dims) {
  const YAML::Node node = value_node(key);
  std::vector<std::vector<double>> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  const std::string name = key_prefix_ + std::string(key);
  if (!node.IsSequence()) fail(key, show(node), "must be a list of [" + std::to_string(dims.size()) + " values]");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node row = node[i];
    const std::string at = position(file_, row.Mark());
    const std::string item = name + "[" + std::to_string(i) + "]";
    if (!row.IsSequence() || row.size() != dims.size())
      throw InputError(at, item, show(row), "must be a list of " + std::to_string(dims.size()) + " values");
    std::vector<double> values;
    for (std::size_t k = 0; k < dims.size(); ++k) {
      const YAML::Node v = row[k];
      if (!v.IsScalar()) throw InputError(at, item, show(v), "must be a number with an optional unit");
      try {
        values.push_back(parse_si(v.Scalar(), dims[k]));
      } catch (const UnitError& e) {
        throw InputError(position(file_, v.Mark()), item + "[" + std::to_string(k) + "]", v.Scalar(),
                         std::string(e.what()) + " (a number with an optional unit of " + describe(dims[k]) + ")");
      }
    }
    out.push_back(std::move(values));
  }
  return out;
}

void MapReader::finish() const {
  if (!map_.IsDefined() || map_.IsNull()) return;
  if (!map_.IsMap()) throw InputError(position(file_, map_.Mark()), "expected a mapping of keys");
  for (const auto& kv : map_) {
    const std::string& key = kv.first.Scalar();
    if (used_.count(key)) continue;
    std::string known;
    for (const std::string& k : used_) known += (known.empty() ? "" : ", ") + k;
    const std::string at = kv.second.Mark().is_null() ? override_label(key_prefix_ + key) : position(file_, kv.first.Mark());
    throw InputError(at, key_prefix_ + key, show(kv.second), "unknown key (known: " + known + ")");
  }
}

}  // namespace offroad::scenarios
