#include "scenarios/spec/parameter_files.h"

#include "scenarios/spec/compiled_scenario.h"
#include "scenarios/spec/field_reader.h"
#include "scenarios/spec/implement_file.h"
#include "scenarios/spec/tractor_file.h"
#include "scenarios/spec/trailer_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "tyre/soil_fields.h"
#include "tyre/tyre_spec_fields.h"

namespace offroad::scenarios {

namespace fs = std::filesystem;

namespace {

// Shipped files of a kind live in a folder named for it; scenarios in the data folder itself.
std::string folder_of(std::string_view kind) { return kind == "scenario" ? std::string(".") : std::string(kind) + "s"; }

// The document's kind, checked against what the caller expects ("" accepts any shipped kind).
std::string read_kind(MapReader& reader, std::string_view expected) {
  const std::vector<std::string_view> kinds = {"soil", "tyre", "tractor", "implement", "trailer", "scenario"};
  if (!reader.has("kind")) reader.fail("kind", "(missing)", "required key, one of soil, tyre, tractor, implement, trailer, scenario");
  const std::string kind = reader.choice("kind", kinds, "");
  if (!expected.empty() && kind != expected) reader.fail("kind", kind, "must be " + std::string(expected) + " here");
  return kind;
}

constexpr int kMaxBaseDepth = 8;

// The keys of a derived file as overrides of its base, each at its position: every scalar under
// its mappings, by dotted path; `kind` and `base` are its own.
void collect_derived_keys(const YAML::Node& map, const std::string& file, const std::string& prefix,
                          std::vector<Override>& out) {
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (prefix.empty() && (key == "kind" || key == "base")) continue;
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    const YAML::Mark m = kv.second.Mark();
    const std::string where = file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
    if (key.find('.') != std::string::npos)
      throw InputError(where, path, std::nullopt, "unknown key (a nested key is written as a mapping: 'front:' then 'track:')");
    if (kv.second.IsMap()) {
      collect_derived_keys(kv.second, file, path, out);
    } else if (kv.second.IsScalar() || kv.second.IsNull()) {
      out.push_back({path, kv.second.IsNull() ? std::string() : kv.second.Scalar(), where});
    } else {
      throw InputError(where, path, "(a list)", "must be a single value (a list of numbers is written '16, 10.5')");
    }
  }
}

// `chain`: the files of the variants read so far on the way to this one, outermost first.
// `text`, when given, is the document's YAML in memory and `path` the name messages give it.
ParameterDocument load_document_at_depth(const std::string& path, std::string_view kind,
                                         const std::vector<Override>& overrides, std::vector<std::string>& chain,
                                         const std::string* text = nullptr) {
  YAML::Node root = text != nullptr ? load_yaml_text(*text, path) : load_yaml_file(path);
  if (!root.IsMap()) throw InputError(path + ":1:1", "expected a mapping of keys at the top level");
  const YAML::Node& const_root = root;
  if (!const_root["base"].IsDefined()) {
    apply_overrides(root, overrides);
    return {path, root, {}, {path}};
  }
  MapReader r(root, path, "", std::string(kind));
  const std::string kind_here = read_kind(r, kind);
  const std::string base = r.required_text("base");
  if (chain.size() >= static_cast<std::size_t>(kMaxBaseDepth))
    r.fail("base", base, "a chain of bases deeper than " + std::to_string(kMaxBaseDepth));
  const Origin at{r.where("base"), "base"};
  const std::string base_path = resolve_named_in(base, kind_here, path, at);
  std::error_code ec;
  const std::string here = fs::weakly_canonical(path, ec).string(), next = fs::weakly_canonical(base_path, ec).string();
  if (next == here) r.fail("base", base, "names this file itself");
  chain.push_back(here);
  if (std::find(chain.begin(), chain.end(), next) != chain.end()) {
    // A cycle: name it, from the file it comes back to.
    std::string cycle;
    for (auto f = std::find(chain.begin(), chain.end(), next); f != chain.end(); ++f) cycle += fs::path(*f).filename().string() + " -> ";
    r.fail("base", base, "a cycle of bases (" + cycle + fs::path(next).filename().string() + ")");
  }
  std::vector<Override> derived;
  collect_derived_keys(root, path, "", derived);
  std::vector<Override> all = derived;
  all.insert(all.end(), overrides.begin(), overrides.end());
  ParameterDocument d = load_document_at_depth(base_path, kind_here, all, chain);
  d.derived.insert(d.derived.end(), derived.begin(), derived.end());  // in the order applied: this file's last
  d.files.insert(d.files.begin(), path);
  return d;
}

}  // namespace

ParameterDocument load_parameter_document(const std::string& path, std::string_view kind,
                                          const std::vector<Override>& overrides) {
  std::vector<std::string> chain;
  return load_document_at_depth(path, kind, overrides, chain);
}

InputError at_derived_origin(const InputError& e, const ParameterDocument& d, const std::vector<Override>& overrides,
                             std::string_view prefix) {
  std::vector<Override> in_order = d.derived;
  for (Override o : overrides) {
    o.where.clear();  // in force over the derived file's key: the error stays the caller's to place
    in_order.push_back(std::move(o));
  }
  const InputError moved = at_override_origin(e, in_order, prefix, "");
  // A key the variant's keys made required (a hard surface made soft needs a cohesion) is missing
  // from the variant, not from its base: said at the variant's first line.
  if (d.files.size() > 1 && moved.value() == std::optional<std::string>("(missing)") &&
      moved.where().rfind(d.path + ":", 0) == 0)
    return moved.moved_to(d.files.front() + ":1:1");
  return moved;
}

std::string data_dir() {
  if (const char* env = std::getenv("OFFROAD_DATA_DIR"); env != nullptr && *env != '\0') return env;
  return OFFROAD_DEFAULT_DATA_DIR;
}

std::vector<CatalogEntry> list_catalog(std::string_view kind) {
  std::vector<CatalogEntry> entries;
  const fs::path dir = fs::path(data_dir()) / folder_of(kind);
  std::error_code ec;
  for (const auto& file : fs::directory_iterator(dir, ec)) {
    if (file.path().extension() != ".yaml") continue;
    CatalogEntry e;
    e.path = file.path().string();
    e.name = file.path().stem().string();
    try {
      const YAML::Node root = load_yaml_file(e.path);
      if (root["description"]) e.description = root["description"].as<std::string>("");
    } catch (const std::exception&) {
      e.description = "(unreadable: run offroad check " + e.path + ")";
    }
    entries.push_back(std::move(e));
  }
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return entries;
}

std::string absolute_path(const std::string& path) {
  std::error_code ec;
  return fs::weakly_canonical(fs::absolute(path), ec).string();
}

bool names_a_path(std::string_view name_or_path) {
  return name_or_path.find('/') != std::string_view::npos ||
         (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".yaml");
}

std::string resolve_named_in(std::string_view name_or_path, std::string_view kind, const std::string& naming_file,
                             const Origin& origin) {
  if (!names_a_path(name_or_path)) return resolve_parameter_file(name_or_path, kind, &origin);
  const fs::path given(name_or_path);
  if (given.is_relative()) {
    const fs::path beside = fs::path(naming_file).parent_path() / given;
    if (fs::exists(beside)) return beside.lexically_normal().string();
  }
  if (fs::exists(given)) return given.string();
  throw InputError(origin.where, origin.key, std::string(name_or_path),
                   "no such " + std::string(kind) + " file" +
                       (given.is_relative() ? " (looked up beside " + naming_file + ", then in the working folder)" : ""));
}

std::string resolve_parameter_file(std::string_view name_or_path, std::string_view kind, const Origin* origin) {
  if (names_a_path(name_or_path)) return std::string(name_or_path);
  const fs::path candidate = fs::path(data_dir()) / folder_of(kind) / (std::string(name_or_path) + ".yaml");
  if (fs::exists(candidate)) return candidate.string();
  std::string known;
  for (const CatalogEntry& e : list_catalog(kind)) known += (known.empty() ? "" : ", ") + e.name;
  const Origin option{"offroad", "--" + std::string(kind)};
  const Origin& at = origin != nullptr ? *origin : option;
  throw InputError(at.where, at.key, std::string(name_or_path),
                   "unknown " + std::string(kind) + " (known: " + known + "; or a path to a .yaml file)");
}

tyre::Soil read_soil(MapReader& r) {
  tyre::Soil s;
  read_fields(r, tyre::kSoilFields, s);
  if (s.is_hard) {
    // What a hard surface is to the soil-shear models (docs/models.md, "Hard surfaces"): Coulomb
    // friction mu sigma, as a soil of no cohesion and a friction angle of atan(mu).
    s.cohesion_Pa = 0.0;
    s.friction_angle_rad = std::atan(s.friction_coefficient);
    s.adhesion_Pa = 0.0;
    s.rubber_friction_angle_rad = s.friction_angle_rad;
    s.cohesive_modulus = 0.0;
    s.frictional_modulus = 0.0;
  }
  r.finish();
  return s;
}

tyre::TyreSpec read_tyre(MapReader& r) {
  tyre::TyreSpec t;
  read_fields(r, tyre::kTyreSpecFields, t);
  r.finish();
  return t;
}

namespace {

// Reads a document of `kind` with `read`, an error in a derived file's key moved to its place.
template <class Read>
auto read_parameter_document(const std::string& path, std::string_view kind, const std::vector<Override>& overrides,
                             std::vector<std::string>* files_read, Read read, const std::string* text = nullptr) {
  std::vector<std::string> chain;
  const ParameterDocument d = load_document_at_depth(path, kind, overrides, chain, text);
  if (files_read != nullptr) *files_read = d.files;
  try {
    MapReader r(d.root, d.path, "", std::string(kind));
    read_kind(r, kind);
    return read(r);
  } catch (const InputError& e) {
    throw at_derived_origin(e, d, overrides, kind);
  }
}

}  // namespace

tyre::Soil load_soil(std::string_view name_or_path, const std::vector<Override>& overrides, const Origin* origin,
                     std::vector<std::string>* files_read) {
  return read_parameter_document(resolve_parameter_file(name_or_path, "soil", origin), "soil", overrides, files_read,
                                 [](MapReader& r) { return read_soil(r); });
}

tyre::TyreSpec load_tyre(std::string_view name_or_path, const std::vector<Override>& overrides, const Origin* origin,
                         std::vector<std::string>* files_read) {
  return read_parameter_document(resolve_parameter_file(name_or_path, "tyre", origin), "tyre", overrides, files_read,
                                 [](MapReader& r) { return read_tyre(r); });
}

tyre::Soil load_soil_text(const std::string& yaml, const std::string& name, const std::vector<Override>& overrides) {
  return read_parameter_document(name, "soil", overrides, nullptr, [](MapReader& r) { return read_soil(r); }, &yaml);
}

tyre::TyreSpec load_tyre_text(const std::string& yaml, const std::string& name, const std::vector<Override>& overrides) {
  return read_parameter_document(name, "tyre", overrides, nullptr, [](MapReader& r) { return read_tyre(r); }, &yaml);
}

const tyre::ModelInfo& model_named(std::string_view name, const Origin& origin) {
  if (const tyre::ModelInfo* info = tyre::find_model(name)) return *info;
  std::vector<std::string> known;
  for (const tyre::ModelInfo& m : tyre::registered_models()) known.emplace_back(m.name);
  throw InputError(origin.where, origin.key, std::string(name), "unknown model (known: " + joined(known) + ")");
}

TyreSoilOverrides split_tyre_soil_overrides(const std::vector<std::string>& sets, const std::string& where) {
  TyreSoilOverrides out;
  for (const std::string& text : sets) {
    auto [prefix, override_value] = split_override(text);
    if (prefix == "tyre") out.tyre.push_back(override_value);
    else if (prefix == "soil") out.soil.push_back(override_value);
    else throw InputError(where, "--set", text, "prefix '" + prefix + "' must be tyre or soil");
  }
  return out;
}

std::unique_ptr<tyre::TyreModel> make_model_on(const tyre::ModelInfo& info, const tyre::TyreSpec& spec,
                                               const tyre::Soil& soil, const Origin& origin) {
  try {
    return info.make(spec, soil);
  } catch (const std::invalid_argument& e) {
    throw InputError(origin.where, origin.key, std::string(info.name),
                     std::string(e.what()) + " (tyre '" + spec.name + "', soil '" + soil.name + "')");
  }
}

std::string kind_of_file(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (!root.IsMap() || !root["kind"] || !root["kind"].IsScalar()) return "";
  return root["kind"].Scalar();
}

std::string check_file(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (!root.IsMap()) throw InputError(path + ":1:1", "expected a mapping of keys at the top level");
  MapReader top(root, path);
  const std::string kind = read_kind(top, "");
  if (kind == "soil") return "soil '" + load_soil(path).name + "'";
  if (kind == "tyre") return "tyre '" + load_tyre(path).name + "'";
  if (kind == "implement") return "implement '" + load_implement(path).name + "'";
  if (kind == "tractor") {
    const std::string name = load_tractor(path).name;
    check_tractor_file(path);
    return "tractor '" + name + "'";
  }
  if (kind == "trailer") {
    const std::string name = load_trailer(path).name;
    check_trailer_file(path);
    return "trailer '" + name + "'";
  }
  // A scenario is checked by compiling it, as a run would.
  return "scenario '" + compile_scenario(path).scenario.name + "'";
}

}  // namespace offroad::scenarios
