// Trailer description files (kind: trailer): read strictly with units into vehicle::TrailerSpec,
// as tractor files are (tractor_file.h): every key optional but kind and name, `base:` derives a
// variant, unknown keys are errors; the keys, rules and defaults are vehicle/trailer_spec_fields.h's.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scenarios/io/yaml_reader.h"
#include "tyre/tyre_spec.h"
#include "vehicle/trailer_spec.h"

namespace offroad::scenarios {

// Reads the body of a `kind: trailer` document (the kind is checked by the caller).
vehicle::TrailerSpec read_trailer(MapReader& reader);

// The trailer and the tyre its axle names, with the files read for each (provenance).
struct TrailerWithTyre {
  vehicle::TrailerSpec trailer;
  tyre::TyreSpec tyre;
  std::vector<std::string> trailer_files, tyre_files;
};

// Resolves a name of scenarios/trailers or a path, parses, applies overrides (dotted keys of the
// trailer file: the scenario's trailer_set, --set trailer.KEY=VALUE), validates. Throws InputError.
vehicle::TrailerSpec load_trailer(std::string_view name_or_path, const std::vector<Override>& overrides = {},
                                  const Origin* origin = nullptr);
TrailerWithTyre load_trailer_with_tyre(std::string_view name_or_path, const std::vector<Override>& overrides = {},
                                       const Origin* origin = nullptr);

}  // namespace offroad::scenarios
