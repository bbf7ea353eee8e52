#include "scenarios/spec/compiled_scenario.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "scenarios/io/sha256.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/spec/scenario_file.h"
#include "sim/world.h"
#include "tyre/model_registry.h"
#include "tyre/tyre_map.h"
#include "scenarios/spec/implement_file.h"
#include "vehicle/tractor.h"
#include "vehicle/trailer.h"

namespace offroad::scenarios {

namespace {

// Whether segments p0-p1 and q0-q1 share a point (touching counts).
bool segments_meet(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0,
                   const Eigen::Vector2d& q1) {
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  auto within = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
    return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
           p.y() <= std::max(a.y(), b.y());
  };
  const double d1 = cross(q0, q1, p0), d2 = cross(q0, q1, p1), d3 = cross(p0, p1, q0), d4 = cross(p0, p1, q1);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && within(q0, q1, p0)) || (d2 == 0 && within(q0, q1, p1)) || (d3 == 0 && within(p0, p1, q0)) ||
         (d4 == 0 && within(p0, p1, q1));
}

// A zone's polygon must be simple (no edge meets another except its neighbours at their shared
// vertex), so that "inside" means one thing; a bow-tie is refused at its position.
void check_zone_polygon(const ZoneSpec& z) {
  const std::vector<Eigen::Vector2d>& p = z.polygon;
  const Origin& at = z.polygon_origin;
  if (p.size() > kMaxZoneVertices)
    throw InputError(at.where, at.key, std::to_string(p.size()) + " points",
                     "at most " + std::to_string(kMaxZoneVertices) + " vertices");
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
      if (neighbours) {
        if (p[i] == p[(i + 1) % n] || p[j] == p[(j + 1) % n])
          throw InputError(at.where, at.key, "(a polygon)", "two neighbouring vertices coincide");
        continue;
      }
      if (segments_meet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]))
        throw InputError(at.where, at.key, "(a polygon)",
                         "edges " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                             " cross: a zone must be a simple polygon (vertices in order around it)");
    }
  }
}

std::string override_key(const std::string& name, const std::vector<Override>& overrides) {
  std::string key = name;
  for (const Override& o : overrides) key += "\n" + o.path + "=" + o.value;
  return key;
}

// A tractor or trailer file with the scenario's overrides of it, loaded once per name and overrides
// (a study's cases share it) with `load`; an error an override caused is moved to where the
// scenario set it (`prefix` for --set, `section` in the file).
template <class Entry, class Load>
const Entry& load_once(std::map<std::string, Entry>& loaded, const std::string& name, const std::vector<Override>& overrides,
                       std::string_view prefix, std::string_view section, Load load) {
  const std::string key = override_key(name, overrides);
  auto it = loaded.find(key);
  if (it == loaded.end()) {
    try {
      it = loaded.emplace(key, load()).first;
    } catch (const InputError& e) {
      throw at_override_origin(e, overrides, prefix, section);
    }
  }
  return it->second;
}

const tyre::Soil& soil_named(const std::string& name, const Origin& origin, CompileCache& cache) {
  auto it = cache.soils.find(name);
  if (it == cache.soils.end()) {
    it = cache.soils.emplace(name, load_soil(name, {}, &origin, &cache.soil_files[name])).first;
  }
  return it->second;
}

// `files` (a file named, then its bases) as sources of `role`, each hashed once per cache.
void add_sources(std::vector<SourceFile>& sources, const std::string& role, const std::vector<std::string>& files,
                 CompileCache& cache) {
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string path = absolute_path(files[i]);
    auto h = cache.hashes.find(path);
    if (h == cache.hashes.end()) h = cache.hashes.emplace(path, sha256_of_file(path)).first;
    sources.push_back({i == 0 ? role : role + " base", path, h->second});
  }
}

std::shared_ptr<const sim::Heightfield> heightfield_of(const TerrainSpec& t, CompileCache& cache) {
  char scaling[96];
  std::snprintf(scaling, sizeof scaling, "\n%.17g %.17g %.17g", t.heightfield_spacing_m, t.heightfield_z_min_m,
                t.heightfield_z_max_m);
  const std::string key = t.heightfield_file + scaling;
  if (auto it = cache.heightfields.find(key); it != cache.heightfields.end()) return it->second;
  const std::string& f = t.heightfield_file;
  const bool png = f.size() > 4 && f.substr(f.size() - 4) == ".png";
  try {
    auto field = std::make_shared<const sim::Heightfield>(
        png ? sim::heightfield_from_png(f, t.heightfield_spacing_m, t.heightfield_z_min_m, t.heightfield_z_max_m)
            : sim::heightfield_from_csv(f, t.heightfield_spacing_m));
    cache.heightfields.emplace(key, field);
    return field;
  } catch (const std::runtime_error& e) {
    throw InputError(t.file_origin.where, t.file_origin.key, f, e.what());
  }
}

// Each axle's tyre model on each soil at the extremes of the range a run's tyre map spans (slip -1
// and 1, slip angle 0 and 89 deg, 4 x the static load): a value out of any physical range (a
// cohesion of 1e300 Pa) overflows there first, and is refused here rather than when the map is built.
// Where the soil of index `i` was named, and the name as written there: the terrain's soil, or the
// first zone that names it.
std::pair<const Origin&, const std::string&> soil_origin(const CompiledScenario& c, std::size_t i) {
  for (std::size_t z = 0; z < c.zone_soils.size(); ++z)
    if (i > 0 && c.zone_soils[z] == static_cast<int>(i))
      return {c.scenario.terrain.zones[z].soil_origin, c.scenario.terrain.zones[z].soil};
  return {c.scenario.terrain.soil_origin, c.scenario.terrain.soil};
}

void probe_extremes(const CompiledScenario& c, const vehicle::Tractor& tractor) {
  const tyre::TyreMapGrid grid;
  for (vehicle::Axle a : vehicle::all_axles) {
    const tyre::ModelInfo& info = vehicle::tyre_model_of(a == vehicle::Axle::front ? c.tractor.front : c.tractor.rear);
    const tyre::TyreSpec& tyre = a == vehicle::Axle::front ? c.front_tyre : c.rear_tyre;
    const double load = 4.0 * tractor.static_wheel_load_N(vehicle::left_wheel(a));
    for (std::size_t i = 0; i < c.soils.size(); ++i) {
      const tyre::Soil& soil = c.soils[i];
      const std::unique_ptr<tyre::TyreModel> model = info.make(tyre, soil);
      for (double slip : {-1.0, 1.0})
        for (double angle : {0.0, grid.slip_angle_max_rad}) {
          const tyre::TyreForces f = model->evaluate(tyre::OperatingPoint{slip, angle, load, 1.0});
          for (const std::optional<double>& q : {f.fx_N, f.fy_N, f.mz_Nm, f.sinkage_m, f.axle_torque_Nm})
            if (q && !std::isfinite(*q)) {
              char at[160];
              std::snprintf(at, sizeof at, "at slip %g, slip angle %.0f deg, load %.0f N", slip, angle * 180.0 / M_PI, load);
              const auto [o, written] = soil_origin(c, i);
              throw InputError(o.where, o.key, written,
                               "the tyre model '" + std::string(info.name) + "' of tyre '" + tyre.name +
                                   "' gives a non-finite force on this soil " + at +
                                   ": a value of the soil or the tyre is beyond any physical range");
            }
        }
    }
  }
}

// Builds the tractor on the terrain in a scratch world, tyre maps off (the models evaluated
// directly: no table is built, the checks are the same), so that what the constructor refuses is
// refused here, at the tractor's key.
void dry_build(const CompiledScenario& c, CompileCache& cache) {
  const Scenario& s = c.scenario;
  std::string key = override_key(s.tractor, s.tractor_overrides);
  for (const tyre::Soil& soil : c.soils) key += "\n" + soil.name;
  char terrain[256];  // eight numbers of at most 24 characters each
  std::snprintf(terrain, sizeof terrain, "\n%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<int>(s.terrain.shape),
                s.terrain.slope_rad, s.terrain.uphill_azimuth_rad, s.initial.x_m, s.initial.y_m, s.initial.heading_rad,
                s.initial.speed_mps, s.time_step_s);
  key += terrain + s.terrain.heightfield_file;
  if (c.has_trailer()) key += "\ntrailer " + override_key(s.trailer, s.trailer_overrides);
  // The implements by their place in the scenario (each loaded once per compile) and starting lift.
  char lifts[64];
  std::snprintf(lifts, sizeof lifts, "\n%.17g %.17g", s.inputs.lift_m.at(0.0), s.inputs.front_lift_m.at(0.0));
  key += "\n" + s.implements.rear + "\n" + s.implements.front + lifts;
  for (const ZoneSpec& z : s.terrain.zones) {
    key += "\n" + z.soil;
    for (const Eigen::Vector2d& p : z.polygon) {
      char xy[64];
      std::snprintf(xy, sizeof xy, " %.17g,%.17g", p.x(), p.y());
      key += xy;
    }
  }
  if (cache.dry_builds.count(key)) return;
  vehicle::TractorSpec spec = c.tractor;
  spec.front.tyre_map = spec.rear.tyre_map = vehicle::TyreMapMode::off;
  try {
    const sim::Terrain ground = c.terrain();
    sim::WorldParams wp;
    wp.step_s = s.time_step_s;
    sim::World world(wp);
    const vehicle::Placement at{s.initial.x_m, s.initial.y_m, s.initial.heading_rad, s.initial.speed_mps};
    const vehicle::Tractor tractor(world, ground, spec, c.front_tyre, c.rear_tyre, at, nullptr, c.equipment());
    probe_extremes(c, tractor);
    if (c.has_trailer()) {
      vehicle::TrailerSpec trailer = c.trailer;
      trailer.axle.tyre_map = vehicle::TyreMapMode::off;
      try {
        const vehicle::Trailer built(world, ground, trailer, c.trailer_tyre, tractor);
      } catch (const std::exception& e) {
        std::string why = e.what();
        if (why.rfind("Trailer: ", 0) == 0) why = why.substr(9);
        why = "the trailer cannot be built: " + why + " (tyre '" + c.trailer_tyre.name + "' on soil '" + c.soils.front().name + "')";
        if (s.trailer_origin.key.empty()) throw InputError(s.trailer_origin.where, why);
        throw InputError(s.trailer_origin.where, s.trailer_origin.key, s.trailer, why);
      }
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    std::string why = e.what();
    if (why.rfind("Tractor: ", 0) == 0) why = why.substr(9);
    // An axle that the implements unload is the implements' doing: reported at the one named last.
    const bool carried = why.rfind("what it carries", 0) == 0;
    const Origin* implement = !s.implements.front.empty() ? &s.implements.front_origin
                              : !s.implements.rear.empty() ? &s.implements.rear_origin
                                                           : nullptr;
    if (carried && implement != nullptr)
      throw InputError(implement->where, implement->key,
                       implement == &s.implements.front_origin ? s.implements.front : s.implements.rear,
                       "the tractor '" + c.tractor.name + "' cannot carry it: " + why);
    why = "the tractor cannot be built: " + why + " (tyres '" + c.front_tyre.name + "' and '" + c.rear_tyre.name +
          "' on soil '" + c.soils.front().name + "')";
    if (s.tractor_origin.key.empty()) throw InputError(s.tractor_origin.where, why);
    throw InputError(s.tractor_origin.where, s.tractor_origin.key, s.tractor, why);
  }
  cache.dry_builds.emplace(key, true);
}

}  // namespace

namespace {

// What a file checked alone is built as: the tractor (a path, or the default scenario's) with its
// tyres at rest on flat ground of the default soil.
CompiledScenario alone_on_default_ground(const std::string& tractor) {
  CompiledScenario c;
  const TractorWithTyres t = load_tractor_with_tyres(tractor);
  c.tractor = t.tractor;
  c.front_tyre = t.front_tyre;
  c.rear_tyre = t.rear_tyre;
  c.scenario.tractor = tractor;
  c.soils.push_back(load_soil(c.scenario.terrain.soil));
  return c;
}

}  // namespace

void check_tractor_file(const std::string& path) {
  CompiledScenario c = alone_on_default_ground(path);
  c.scenario.tractor_origin = {path, ""};  // the file itself: no key to name
  CompileCache cache;
  dry_build(c, cache);
}

void check_trailer_file(const std::string& path) {
  CompiledScenario c = alone_on_default_ground(Scenario{}.tractor);
  const TrailerWithTyre trailer = load_trailer_with_tyre(path);
  c.trailer = trailer.trailer;
  c.trailer_tyre = trailer.tyre;
  c.scenario.trailer = path;
  c.scenario.trailer_origin = {path, ""};  // the file itself: no key to name
  CompileCache cache;
  dry_build(c, cache);
}

vehicle::Equipment CompiledScenario::equipment() const {
  vehicle::Equipment e;
  if (rear_implement) e.rear_implement = &*rear_implement;
  if (front_implement) e.front_implement = &*front_implement;
  e.rear_initial_lift_m = scenario.inputs.lift_m.at(0.0);
  e.front_initial_lift_m = scenario.inputs.front_lift_m.at(0.0);
  // The trailer's nose on the hitch, under the world's gravity (sim::WorldParams, as the run's).
  if (has_trailer()) e.hitch_static_load_N = vehicle::static_hitch_load_N(trailer, sim::WorldParams{}.gravity_mps2.norm());
  return e;
}

sim::Terrain CompiledScenario::terrain() const {
  std::optional<sim::Terrain> t;
  switch (scenario.terrain.shape) {
    case TerrainSpec::Shape::flat:
    case TerrainSpec::Shape::tilt_table: t = sim::Terrain::flat(soils); break;  // the platform stays put; gravity turns
    case TerrainSpec::Shape::plane: t = sim::Terrain::plane(soils, scenario.terrain.slope_rad, scenario.terrain.uphill_azimuth_rad); break;
    case TerrainSpec::Shape::heightfield: t = sim::Terrain::heightfield(soils, *heightfield); break;
  }
  for (std::size_t i = 0; i < scenario.terrain.zones.size(); ++i)
    t->zones().add_polygon(scenario.terrain.zones[i].name, scenario.terrain.zones[i].polygon, zone_soils[i]);
  return std::move(*t);
}

CompiledScenario compile_scenario(const std::string& path, const std::vector<Override>& overrides, CompileCache* shared) {
  CompileCache own;
  CompileCache& cache = shared != nullptr ? *shared : own;
  CompiledScenario c;
  c.scenario = load_scenario(path, overrides);
  const Scenario& s = c.scenario;

  // Soils by name, each once, the terrain's first.
  std::vector<std::string> names;
  auto index_of = [&](const std::string& name, const Origin& origin) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    c.soils.push_back(soil_named(name, origin, cache));
    names.push_back(name);
    return static_cast<int>(names.size()) - 1;
  };
  index_of(s.terrain.soil, s.terrain.soil_origin);
  for (const ZoneSpec& z : s.terrain.zones) {
    check_zone_polygon(z);
    c.zone_soils.push_back(index_of(z.soil, z.soil_origin));
  }
  if (s.terrain.shape == TerrainSpec::Shape::heightfield) c.heightfield = heightfield_of(s.terrain, cache);

  const TractorWithTyres& tractor = load_once(cache.tractors, s.tractor, s.tractor_overrides, "tractor", "tractor_set", [&] {
    return load_tractor_with_tyres(s.tractor, s.tractor_overrides, &s.tractor_origin);
  });
  c.tractor = tractor.tractor;
  c.front_tyre = tractor.front_tyre;
  c.rear_tyre = tractor.rear_tyre;
  const TrailerWithTyre* trailer = nullptr;
  if (!s.trailer.empty()) {
    trailer = &load_once(cache.trailers, s.trailer, s.trailer_overrides, "trailer", "trailer_set",
                         [&] { return load_trailer_with_tyre(s.trailer, s.trailer_overrides, &s.trailer_origin); });
    c.trailer = trailer->trailer;
    c.trailer_tyre = trailer->tyre;
  } else if (!s.trailer_overrides.empty()) {
    const Override& o = s.trailer_overrides.front();
    throw InputError(o.where.empty() ? std::string("offroad") : o.where, o.where.empty() ? "--set trailer." + o.path : o.path,
                     o.value, "needs a trailer: the scenario names none");
  }
  std::vector<std::string> rear_implement_files, front_implement_files;
  if (!s.implements.rear.empty())
    c.rear_implement = load_implement_named_in(s.implements.rear, path, s.implements.rear_origin, &rear_implement_files);
  if (!s.implements.front.empty())
    c.front_implement =
        load_implement_named_in(s.implements.front, path, s.implements.front_origin, &front_implement_files);
  dry_build(c, cache);
  // A terrain with memory needs every soft soil's unloading-reloading line (tyre/repetitive_loading.h).
  if (s.terrain.memory)
    for (std::size_t i = 0; i < c.soils.size(); ++i) {
      const tyre::Soil& soil = c.soils[i];
      if (soil.is_hard || soil.unloading_modulus > 0.0 || soil.unloading_modulus_slope > 0.0) continue;
      const auto [o, written] = soil_origin(c, i);
      throw InputError(o.where, o.key, written,
                       "the terrain keeps memory (terrain.memory: on, the default) but this soil gives no "
                       "unloading_modulus_slope (A_u) nor unloading_modulus (k_0): add them to its file, or set "
                       "terrain.memory: off");
    }

  // A tilt table's platform is rigid (ISO 16231-2): the static stability angle is the tractor's, not a soil's.
  if (s.terrain.shape == TerrainSpec::Shape::tilt_table)
    for (std::size_t i = 0; i < c.soils.size(); ++i) {
      if (c.soils[i].is_hard) continue;
      const auto [o, written] = soil_origin(c, i);
      throw InputError(o.where, o.key, written, "a tilt table's platform is a hard surface: name a soil with surface: hard");
    }

  c.overrides = overrides;
  add_sources(c.sources, "scenario", {path}, cache);
  add_sources(c.sources, "tractor", tractor.tractor_files, cache);
  add_sources(c.sources, "front tyre", tractor.front_tyre_files, cache);
  add_sources(c.sources, "rear tyre", tractor.rear_tyre_files, cache);
  if (trailer != nullptr) {
    add_sources(c.sources, "trailer", trailer->trailer_files, cache);
    add_sources(c.sources, "trailer tyre", trailer->tyre_files, cache);
  }
  if (c.rear_implement) add_sources(c.sources, "implement", rear_implement_files, cache);
  if (c.front_implement) add_sources(c.sources, "front implement", front_implement_files, cache);
  for (const std::string& name : names) add_sources(c.sources, "soil", cache.soil_files.at(name), cache);
  if (s.terrain.shape == TerrainSpec::Shape::heightfield) add_sources(c.sources, "heightfield", {s.terrain.heightfield_file}, cache);
  return c;
}

}  // namespace offroad::scenarios
