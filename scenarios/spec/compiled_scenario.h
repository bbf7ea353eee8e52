// The compile step: a scenario file, its --set options and every file it names (soils, the tractor
// and its tyres, a heightfield) read, converted to SI and checked, into one value that a run can
// take without meeting bad input. `offroad check` of a scenario is exactly this step; `run` and
// `sweep` run what it gives, so whatever `check` accepts runs, and a bad value is reported with its
// position before any output exists.
//
// Beyond each file's own rules the compiler checks what only shows when the parts meet: a zone's
// soil and polygon, a front drive the tractor lacks, and the tractor on its terrain (a dry build of
// vehicle::Tractor in a scratch world with its tyre models evaluated directly: inertias, tyre
// models, the vertical load tables), so the very checks a run would make are made here once.
#pragma once

#include <map>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/io/yaml_reader.h"
#include "scenarios/spec/scenario.h"
#include "scenarios/spec/tractor_file.h"
#include "scenarios/spec/trailer_file.h"
#include "sim/terrain.h"
#include "tyre/soil.h"
#include "tyre/tyre_spec.h"
#include "vehicle/tractor.h"
#include "vehicle/tractor_spec.h"
#include "vehicle/trailer_spec.h"

namespace offroad::scenarios {

// A file a compiled scenario was made from: what it is to the run ("scenario", "tractor", "front
// tyre", "soil", "heightfield"; "... base" for a variant's base), where, and its content's hash.
struct SourceFile {
  std::string role;
  std::string path;  // absolute
  std::string sha256;
};

struct CompiledScenario {
  Scenario scenario;                 // SI, checked
  std::vector<Override> overrides;   // as given to the compile (--set, a study case's grid values and set)
  std::vector<SourceFile> sources;   // every file read, the scenario first
  std::vector<tyre::Soil> soils;     // by value: [0] the terrain's soil, then the zones' (each name once)
  std::vector<int> zone_soils;       // index into soils of each terrain zone
  std::shared_ptr<const sim::Heightfield> heightfield;  // terrain shape heightfield: the decoded file
  vehicle::TractorSpec tractor;
  tyre::TyreSpec front_tyre, rear_tyre;
  vehicle::TrailerSpec trailer;      // the scenario's trailer and its tyre, when it names one
  tyre::TyreSpec trailer_tyre;
  std::optional<vehicle::ImplementSpec> rear_implement, front_implement;  // the scenario's implements

  bool has_trailer() const { return !scenario.trailer.empty(); }

  // What the tractor carries (implements at their starting lift), for its constructor.
  vehicle::Equipment equipment() const;

  // The terrain the run drives on, made from the above (no file is read).
  sim::Terrain terrain() const;
};

// What the cases of a study share while they are compiled: each soil, tractor and heightfield is
// read once, and a tractor on a terrain is dry-built once.
struct CompileCache {
  std::map<std::string, tyre::Soil> soils;                           // by name as written
  std::map<std::string, TractorWithTyres> tractors;                  // by name and overrides
  std::map<std::string, TrailerWithTyre> trailers;                   // by name and overrides
  std::map<std::string, std::shared_ptr<const sim::Heightfield>> heightfields;  // by file and scaling
  std::map<std::string, bool> dry_builds;                            // by everything the build reads
  std::map<std::string, std::vector<std::string>> soil_files;        // by name as written: the file, its bases
  std::map<std::string, std::string> hashes;                         // sha256 by absolute path
};

// A polygon zone of more vertices than this is refused (its simplicity check is quadratic).
inline constexpr std::size_t kMaxZoneVertices = 1000;

// A tractor file checked alone (`offroad check tractor.yaml`): its tyres loaded and the tractor
// dry-built at rest on flat ground of the default soil. Throws InputError.
void check_tractor_file(const std::string& path);

// A trailer file checked alone: its tyre loaded and the trailer dry-built at rest behind the default
// tractor on flat ground of the default soil. Throws InputError.
void check_trailer_file(const std::string& path);

// Throws InputError.
CompiledScenario compile_scenario(const std::string& path, const std::vector<Override>& overrides = {},
                                  CompileCache* cache = nullptr);

}  // namespace offroad::scenarios
