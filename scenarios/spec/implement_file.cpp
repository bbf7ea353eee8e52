#include "scenarios/spec/implement_file.h"

#include "scenarios/spec/field_reader.h"
#include "scenarios/spec/parameter_files.h"
#include "vehicle/implement_fields.h"

namespace offroad::scenarios {

vehicle::ImplementSpec read_implement(MapReader& r) {
  vehicle::ImplementSpec spec;
  read_fields(r, vehicle::kImplementSpecFields, spec);
  r.finish();
  return spec;
}

namespace {

vehicle::ImplementSpec load_implement_at(const std::string& path, std::vector<std::string>* files) {
  const ParameterDocument d = load_parameter_document(path, "implement", {});
  if (files != nullptr) *files = d.files;
  try {
    MapReader r(d.root, d.path, "", "implement");
    if (!r.has("kind")) r.fail("kind", "(missing)", "required key, must be implement");
    const std::string kind = r.required_text("kind");
    if (kind != "implement") r.fail("kind", kind, "must be implement here");
    return read_implement(r);
  } catch (const InputError& e) {
    throw at_derived_origin(e, d, {}, "implement");
  }
}

}  // namespace

vehicle::ImplementSpec load_implement(std::string_view name_or_path, const Origin* origin, std::vector<std::string>* files) {
  return load_implement_at(resolve_parameter_file(name_or_path, "implement", origin), files);
}

vehicle::ImplementSpec load_implement_named_in(const std::string& name_or_path, const std::string& naming_file,
                                               const Origin& origin, std::vector<std::string>* files) {
  return load_implement_at(resolve_named_in(name_or_path, "implement", naming_file, origin), files);
}

}  // namespace offroad::scenarios
