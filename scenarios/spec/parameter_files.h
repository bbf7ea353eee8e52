// Soil and tyre parameter files (kind: soil, kind: tyre), found by name in the shipped catalogue
// (scenarios/soils, scenarios/tyres) or given as a path. The keys are documented in
// docs/scenarios.md (generated from their field lists, tyre/soil_fields.h and tyre/tyre_spec_fields.h,
// which this code reads them through).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scenarios/io/yaml_reader.h"
#include "tyre/soil.h"
#include "tyre/tyre_spec.h"

namespace offroad::scenarios {

// Folder of the shipped data: $OFFROAD_DATA_DIR, or the source tree's scenarios/ folder.
std::string data_dir();

struct CatalogEntry {
  std::string name;
  std::string description;
  std::string path;
};

// The shipped files of one kind ("soil" or "tyre"), sorted by name.
std::vector<CatalogEntry> list_catalog(std::string_view kind);

// A name of the catalogue or a path to a .yaml file. Throws InputError for an unknown name, at the
// origin of the name (by default the command-line option --KIND).
std::string resolve_parameter_file(std::string_view name_or_path, std::string_view kind, const Origin* origin = nullptr);

// Read the body of a document of that kind (the `kind` key is checked by the caller).
tyre::Soil read_soil(MapReader& reader);
tyre::TyreSpec read_tyre(MapReader& reader);

// Resolve, parse, override, validate. Throws InputError.
tyre::Soil load_soil(std::string_view name_or_path, const std::vector<Override>& overrides = {},
                     const Origin* origin = nullptr);
tyre::TyreSpec load_tyre(std::string_view name_or_path, const std::vector<Override>& overrides = {},
                         const Origin* origin = nullptr);

// Validates any shipped kind of file (soil, tyre, tractor); returns e.g. "soil 'dry-sand-lll'". Throws InputError.
std::string check_file(const std::string& path);

}  // namespace offroad::scenarios
