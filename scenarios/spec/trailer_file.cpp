#include "scenarios/spec/trailer_file.h"

#include "scenarios/spec/field_reader.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/spec/tractor_file.h"
#include "vehicle/trailer_spec_fields.h"

namespace offroad::scenarios {

vehicle::TrailerSpec read_trailer(MapReader& r) {
  vehicle::TrailerSpec t;
  read_fields(r, vehicle::kTrailerSpecFields, t);
  r.finish();
  return t;
}

namespace {

vehicle::TrailerSpec read_trailer_document(const ParameterDocument& d, const std::vector<Override>& overrides) {
  try {
    MapReader r(d.root, d.path, "", "trailer");
    if (!r.has("kind")) r.fail("kind", "(missing)", "required key, must be trailer");
    const std::string kind = r.required_text("kind");
    if (kind != "trailer") r.fail("kind", kind, "must be trailer here");
    return read_trailer(r);
  } catch (const InputError& e) {
    throw at_derived_origin(e, d, overrides, "trailer");
  }
}

}  // namespace

vehicle::TrailerSpec load_trailer(std::string_view name_or_path, const std::vector<Override>& overrides,
                                  const Origin* origin) {
  return read_trailer_document(
      load_parameter_document(resolve_parameter_file(name_or_path, "trailer", origin), "trailer", overrides), overrides);
}

TrailerWithTyre load_trailer_with_tyre(std::string_view name_or_path, const std::vector<Override>& overrides,
                                       const Origin* origin) {
  const ParameterDocument d =
      load_parameter_document(resolve_parameter_file(name_or_path, "trailer", origin), "trailer", overrides);
  TrailerWithTyre out;
  out.trailer = read_trailer_document(d, overrides);
  out.trailer_files = d.files;
  // The tyre is named as a tractor axle's is (tyre_file_of: beside the file that named it first).
  const TyreFile f = tyre_file_of(d, overrides, "axle", out.trailer.axle.tyre);
  out.tyre = load_tyre(f.path, {}, &f.origin, &out.tyre_files);
  return out;
}

}  // namespace offroad::scenarios
