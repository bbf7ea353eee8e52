// Test fixtures from the shipped parameter files (scenarios/soils, scenarios/tyres,
// scenarios/tractors), read by the project's own loader: a test that needs "dry sand" gets the
// dry-sand-lll that users get, never a copy typed into the test or a struct's in-code defaults that
// drift from it. A test that needs a soil no file holds (a limiting case) starts from a shipped one
// and changes only what it is about, saying why. Each file is read once per test program; the
// first call for a name is not thread-safe, so a test that starts threads loads its fixtures first.
#pragma once

#include <cmath>
#include <map>
#include <string>

#include "scenarios/spec/parameter_files.h"
#include "scenarios/spec/tractor_file.h"
#include "tyre/soil.h"
#include "tyre/tyre_spec.h"

namespace offroad::test {

// A shipped soil or hard surface by its catalogue name ("dry-sand-lll", "concrete-dry", ...).
inline const tyre::Soil& shipped_soil(const std::string& name) {
  static std::map<std::string, tyre::Soil> loaded;
  auto it = loaded.find(name);
  if (it == loaded.end()) it = loaded.emplace(name, scenarios::load_soil(name)).first;
  return it->second;
}

// A shipped tyre by its catalogue name ("7.50x18-table-4.1", "13.6-38-estimate").
inline const tyre::TyreSpec& shipped_tyre(const std::string& name) {
  static std::map<std::string, tyre::TyreSpec> loaded;
  auto it = loaded.find(name);
  if (it == loaded.end()) it = loaded.emplace(name, scenarios::load_tyre(name)).first;
  return it->second;
}

// A shipped tractor with its two tyres by its catalogue name ("default-2wd", "default-mfwd").
inline const scenarios::TractorWithTyres& shipped_tractor(const std::string& name) {
  static std::map<std::string, scenarios::TractorWithTyres> loaded;
  auto it = loaded.find(name);
  if (it == loaded.end()) it = loaded.emplace(name, scenarios::load_tractor_with_tyres(name)).first;
  return it->second;
}

// The seed's Table 4.1 set, what most model tests are about: its medium sandy loam and its
// 7.50 x 18 front tyre.
inline const tyre::Soil& table41_soil() { return shipped_soil("sandy-loam-table-4.1"); }
inline const tyre::TyreSpec& table41_tyre() { return shipped_tyre("7.50x18-table-4.1"); }

// A hard surface of friction coefficient mu as the loader makes one (K = 1 mm, no cohesion or
// adhesion, friction angles atan(mu)): the shipped concrete-dry (mu = 0.8) with its mu replaced, for
// tests that sweep the friction or need a grip no shipped surface has (the loader allows mu <= 3).
inline tyre::Soil hard_soil(double mu) {
  tyre::Soil s = shipped_soil("concrete-dry");
  s.name = "hard";
  s.friction_coefficient = mu;
  s.friction_angle_rad = s.rubber_friction_angle_rad = std::atan(mu);
  return s;
}

}  // namespace offroad::test
