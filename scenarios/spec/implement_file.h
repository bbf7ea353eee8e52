// Implement files (kind: implement): read strictly with units into vehicle::ImplementSpec. The
// keys, rules and defaults are the field list's, vehicle/implement_fields.h; `base:` derives a
// variant (parameter_files.h); unknown keys are errors.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scenarios/io/yaml_reader.h"
#include "vehicle/implement.h"

namespace offroad::scenarios {

// Reads the body of a `kind: implement` document (the kind is checked by the caller).
vehicle::ImplementSpec read_implement(MapReader& reader);

// Resolves a name of scenarios/implements or a path (reported at `origin` when unknown), parses,
// validates. `files` receives the file read and its bases, for provenance. Throws InputError.
vehicle::ImplementSpec load_implement(std::string_view name_or_path, const Origin* origin = nullptr,
                                      std::vector<std::string>* files = nullptr);
// The same for a name written in `naming_file` (a scenario): a relative path is looked for beside it first.
vehicle::ImplementSpec load_implement_named_in(const std::string& name_or_path, const std::string& naming_file,
                                               const Origin& origin, std::vector<std::string>* files = nullptr);

}  // namespace offroad::scenarios
