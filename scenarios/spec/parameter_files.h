// Soil and tyre parameter files (kind: soil, kind: tyre), found by name in the shipped catalogue
// (scenarios/soils, scenarios/tyres) or given as a path. The keys are documented in
// docs/scenarios.md (generated from their field lists, tyre/soil_fields.h and tyre/tyre_spec_fields.h,
// which this code reads them through).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "scenarios/io/yaml_reader.h"
#include "tyre/model_registry.h"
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

// A parameter file as read: the document with its overrides applied, the file the document is
// (a derived file's base, when it names one), and every file that went into it, the given one first.
//
// A file with `base: NAME` (a name of the catalogue of its kind, or a path, relative to the file's
// folder when it exists there) is its base with this file's keys set over it: a variant written as
// only the keys that change. Its keys are overrides of the base's, each reported at its place in this
// file, and the caller's overrides come after them. Bases may have bases, 8 deep at most.
struct ParameterDocument {
  std::string path;                    // of the file whose document `root` is
  YAML::Node root;
  std::vector<Override> derived;       // the keys of the derived files, at their positions
  std::vector<std::string> files;      // every file read: the given one, then its bases in turn
};
ParameterDocument load_parameter_document(const std::string& path, std::string_view kind,
                                          const std::vector<Override>& overrides = {});
// Moves an error in a key that a derived file set to that key's place in the file, unless one of
// `overrides` (the caller's, applied after) set the key again: the caller places those.
InputError at_derived_origin(const InputError& e, const ParameterDocument& d, const std::vector<Override>& overrides,
                             std::string_view prefix);

// `path` absolute, with '.', '..' and symbolic links resolved as far as it exists: how provenance and
// `check --dump` name a file, so that one file has one name.
std::string absolute_path(const std::string& path);

// Whether a name given for a file is a path (it has a '/' or ends in .yaml) rather than a name of
// the catalogue: the one rule for every file named by a name or a path.
bool names_a_path(std::string_view name_or_path);

// A file named inside another file (a variant's base, a tractor's tyre): a catalogue name, or a path,
// which when relative is looked up beside `naming_file` first, then from the working folder. A name
// or path not found is reported at `origin`, where it was written. Throws InputError.
std::string resolve_named_in(std::string_view name_or_path, std::string_view kind, const std::string& naming_file,
                             const Origin& origin);

// Read the body of a document of that kind (the `kind` key is checked by the caller).
tyre::Soil read_soil(MapReader& reader);
tyre::TyreSpec read_tyre(MapReader& reader);

// Resolve, parse, override, validate; `files_read`, when given, gets the files read (the one named,
// then its bases: ParameterDocument::files). Throws InputError.
tyre::Soil load_soil(std::string_view name_or_path, const std::vector<Override>& overrides = {},
                     const Origin* origin = nullptr, std::vector<std::string>* files_read = nullptr);
tyre::TyreSpec load_tyre(std::string_view name_or_path, const std::vector<Override>& overrides = {},
                         const Origin* origin = nullptr, std::vector<std::string>* files_read = nullptr);

// The same from a document's YAML text in memory, named `name` in messages (the C interface). A
// `base:` in it is a catalogue name or a path from the working folder.
tyre::Soil load_soil_text(const std::string& yaml, const std::string& name, const std::vector<Override>& overrides = {});
tyre::TyreSpec load_tyre_text(const std::string& yaml, const std::string& name, const std::vector<Override>& overrides = {});

// A tyre model alone, as `offroad tyre`, the C interface and Python make one:
// The registered model of that name, or InputError at `origin` listing the known names.
const tyre::ModelInfo& model_named(std::string_view name, const Origin& origin);
// "tyre.KEY=VALUE" and "soil.KEY=VALUE" overrides, split by their prefix; any other prefix is
// InputError at `where` under the key "--set".
struct TyreSoilOverrides {
  std::vector<Override> tyre, soil;
};
TyreSoilOverrides split_tyre_soil_overrides(const std::vector<std::string>& sets, const std::string& where = "offroad");
// The model on a tyre and a soil. Each file was checked by its own rules; what a constructor may
// still refuse is the two together, which is still the input's fault: InputError at `origin`.
std::unique_ptr<tyre::TyreModel> make_model_on(const tyre::ModelInfo& info, const tyre::TyreSpec& spec,
                                               const tyre::Soil& soil, const Origin& origin);

// The `kind:` a YAML file says it is ("" when it says none, or is not a mapping). Throws InputError
// when the file cannot be read as YAML.
std::string kind_of_file(const std::string& path);

// Validates any shipped kind of file (soil, tyre, tractor); returns e.g. "soil 'dry-sand-lll'". Throws InputError.
std::string check_file(const std::string& path);

}  // namespace offroad::scenarios
