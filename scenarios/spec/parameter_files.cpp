#include "scenarios/spec/parameter_files.h"

#include "scenarios/spec/compiled_scenario.h"
#include "scenarios/spec/field_reader.h"
#include "scenarios/spec/tractor_file.h"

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
  const std::vector<std::string_view> kinds = {"soil", "tyre", "tractor", "scenario"};
  if (!reader.has("kind")) reader.fail("kind", "(missing)", "required key, one of soil, tyre, tractor, scenario");
  const std::string kind = reader.choice("kind", kinds, "");
  if (!expected.empty() && kind != expected) reader.fail("kind", kind, "must be " + std::string(expected) + " here");
  return kind;
}

YAML::Node load_with_overrides(const std::string& path, const std::vector<Override>& overrides) {
  YAML::Node root = load_yaml_file(path);
  if (!root.IsMap()) throw InputError(path + ":1:1", "expected a mapping of keys at the top level");
  apply_overrides(root, overrides);
  return root;
}

}  // namespace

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

std::string resolve_parameter_file(std::string_view name_or_path, std::string_view kind, const Origin* origin) {
  const bool is_path = name_or_path.find('/') != std::string_view::npos ||
                       (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".yaml");
  if (is_path) return std::string(name_or_path);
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

tyre::Soil load_soil(std::string_view name_or_path, const std::vector<Override>& overrides, const Origin* origin) {
  const std::string path = resolve_parameter_file(name_or_path, "soil", origin);
  const YAML::Node root = load_with_overrides(path, overrides);
  MapReader r(root, path, "", "soil");
  read_kind(r, "soil");
  return read_soil(r);
}

tyre::TyreSpec load_tyre(std::string_view name_or_path, const std::vector<Override>& overrides, const Origin* origin) {
  const std::string path = resolve_parameter_file(name_or_path, "tyre", origin);
  const YAML::Node root = load_with_overrides(path, overrides);
  MapReader r(root, path, "", "tyre");
  read_kind(r, "tyre");
  return read_tyre(r);
}

std::string check_file(const std::string& path) {
  const YAML::Node root = load_with_overrides(path, {});
  MapReader r(root, path);
  const std::string kind = read_kind(r, "");
  if (kind == "soil") return "soil '" + read_soil(r).name + "'";
  if (kind == "tyre") return "tyre '" + read_tyre(r).name + "'";
  if (kind == "tractor") {
    const std::string name = read_tractor(r).name;
    check_tractor_file(path);
    return "tractor '" + name + "'";
  }
  // A scenario is checked by compiling it, as a run would.
  return "scenario '" + compile_scenario(path).scenario.name + "'";
}

}  // namespace offroad::scenarios
