#include "scenarios/spec/tractor_file.h"

#include <filesystem>

#include "scenarios/spec/field_reader.h"
#include "scenarios/spec/parameter_files.h"
#include "vehicle/tractor_spec_fields.h"

namespace offroad::scenarios {

vehicle::TractorSpec read_tractor(MapReader& r) {
  vehicle::TractorSpec t;
  read_fields(r, vehicle::kTractorSpecFields, t);
  r.finish();
  return t;
}

vehicle::TractorSpec load_tractor(std::string_view name_or_path, const std::vector<Override>& overrides) {
  const std::string path = resolve_parameter_file(name_or_path, "tractor");
  YAML::Node root = load_yaml_file(path);
  if (!root.IsMap()) throw InputError(path + ":1:1: error: expected a mapping of keys at the top level");
  apply_overrides(root, overrides);
  MapReader r(root, path, "", "tractor");
  if (!r.has("kind")) r.fail("kind", "(missing)", "required key, must be tractor");
  const std::string kind = r.required_text("kind");
  if (kind != "tractor") r.fail("kind", kind, "must be tractor here");
  return read_tractor(r);
}

TractorWithTyres load_tractor_with_tyres(std::string_view name_or_path, const std::vector<Override>& overrides) {
  TractorWithTyres out;
  out.tractor = load_tractor(name_or_path, overrides);
  // A tyre named by a relative path is looked up next to the tractor file first.
  auto tyre_of = [&](const std::string& name) {
    const std::string tractor_path = resolve_parameter_file(name_or_path, "tractor");
    const bool is_path = name.find('/') != std::string::npos;
    if (is_path && !std::filesystem::path(name).is_absolute()) {
      const std::filesystem::path beside = std::filesystem::path(tractor_path).parent_path() / name;
      if (std::filesystem::exists(beside)) return load_tyre(beside.string());
    }
    return load_tyre(name);
  };
  out.front_tyre = tyre_of(out.tractor.front.tyre);
  out.rear_tyre = tyre_of(out.tractor.rear.tyre);
  return out;
}

}  // namespace offroad::scenarios
