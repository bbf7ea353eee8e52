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

namespace {

// The tractor document with the overrides applied, and the reader over it.
struct TractorDocument {
  std::string path;
  YAML::Node root;
};

TractorDocument open_tractor(std::string_view name_or_path, const std::vector<Override>& overrides, const Origin* origin) {
  TractorDocument d;
  d.path = resolve_parameter_file(name_or_path, "tractor", origin);
  d.root = load_yaml_file(d.path);
  if (!d.root.IsMap()) throw InputError(d.path + ":1:1", "expected a mapping of keys at the top level");
  apply_overrides(d.root, overrides);
  return d;
}

vehicle::TractorSpec read_tractor_document(const TractorDocument& d) {
  MapReader r(d.root, d.path, "", "tractor");
  if (!r.has("kind")) r.fail("kind", "(missing)", "required key, must be tractor");
  const std::string kind = r.required_text("kind");
  if (kind != "tractor") r.fail("kind", kind, "must be tractor here");
  return read_tractor(r);
}

}  // namespace

vehicle::TractorSpec load_tractor(std::string_view name_or_path, const std::vector<Override>& overrides,
                                  const Origin* origin) {
  return read_tractor_document(open_tractor(name_or_path, overrides, origin));
}

TractorWithTyres load_tractor_with_tyres(std::string_view name_or_path, const std::vector<Override>& overrides,
                                         const Origin* origin) {
  const TractorDocument d = open_tractor(name_or_path, overrides, origin);
  TractorWithTyres out;
  out.tractor = read_tractor_document(d);
  // A tyre named by a relative path is looked up next to the tractor file first; an unknown one is
  // reported at its key in the tractor file.
  auto tyre_of = [&](const std::string& name, const char* axle) {
    MapReader section = MapReader(d.root, d.path, "", "tractor").section(axle);
    const Origin at{section.where("tyre"), std::string(axle) + ".tyre"};
    const bool is_path = name.find('/') != std::string::npos;
    if (is_path && !std::filesystem::path(name).is_absolute()) {
      const std::filesystem::path beside = std::filesystem::path(d.path).parent_path() / name;
      if (std::filesystem::exists(beside)) return load_tyre(beside.string(), {}, &at);
    }
    return load_tyre(name, {}, &at);
  };
  out.front_tyre = tyre_of(out.tractor.front.tyre, "front");
  out.rear_tyre = tyre_of(out.tractor.rear.tyre, "rear");
  return out;
}

}  // namespace offroad::scenarios
