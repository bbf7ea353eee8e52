// Test fixtures from the shipped parameter files (scenarios/soils, scenarios/tyres), read by the
// project's own loader: a test that needs "dry sand" gets the dry-sand-lll that users get, never a
// copy typed into the test that drifts from it. Each file is read once per test program.
#pragma once

#include <cmath>
#include <map>
#include <string>

#include "scenarios/spec/parameter_files.h"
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
