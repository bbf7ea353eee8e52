#include "scenarios/spec/parameter_files.h"

#include "scenarios/spec/compiled_scenario.h"
#include "scenarios/spec/tractor_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

namespace offroad::scenarios {

namespace fs = std::filesystem;

namespace {

constexpr double kQuarterTurn = std::numbers::pi / 2.0;

tyre::ShearLaw read_shear_law(MapReader& r) {
  return r.choice("shear_law", {"exponential", "bilinear"}, "exponential") == "bilinear" ? tyre::ShearLaw::bilinear
                                                                                       : tyre::ShearLaw::exponential;
}

// Shipped files of a kind live in a folder named for it; scenarios in the data folder itself.
std::string folder_of(std::string_view kind) { return kind == "scenario" ? std::string(".") : std::string(kind) + "s"; }

// The document's kind, checked against what the caller expects ("" accepts any shipped kind).
std::string read_kind(MapReader& reader, std::string_view expected) {
  const std::vector<std::string_view> kinds = {"soil", "tyre", "tractor", "scenario"};
  if (!reader.has("kind")) reader.fail("kind", "(missing)", "required key, one of soil, tyre, tractor, scenario");
  const std::string kind = reader.choice("kind", kinds, "");
  if (!expected.empty() && kind != expected) reader.fail("kind", kind, "must be " + std::string(expected) + " here");
  return kind;
}

YAML::Node load_with_overrides(const std::string& path, const std::vector<Override>& overrides) {
  YAML::Node root = load_yaml_file(path);
  if (!root.IsMap()) throw InputError(path + ":1:1", "expected a mapping of keys at the top level");
  apply_overrides(root, overrides);
  return root;
}

}  // namespace

std::string data_dir() {
  if (const char* env = std::getenv("OFFROAD_DATA_DIR"); env != nullptr && *env != '\0') return env;
  return OFFROAD_DEFAULT_DATA_DIR;
}

std::vector<CatalogEntry> list_catalog(std::string_view kind) {
  std::vector<CatalogEntry> entries;
  const fs::path dir = fs::path(data_dir()) / folder_of(kind);
  std::error_code ec;
  for (const auto& file : fs::directory_iterator(dir, ec)) {
    if (file.path().extension() != ".yaml") continue;
    CatalogEntry e;
    e.path = file.path().string();
    e.name = file.path().stem().string();
    try {
      const YAML::Node root = load_yaml_file(e.path);
      if (root["description"]) e.description = root["description"].as<std::string>("");
    } catch (const std::exception&) {
      e.description = "(unreadable: run offroad check " + e.path + ")";
    }
    entries.push_back(std::move(e));
  }
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return entries;
}

std::string resolve_parameter_file(std::string_view name_or_path, std::string_view kind, const Origin* origin) {
  const bool is_path = name_or_path.find('/') != std::string_view::npos ||
                       (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".yaml");
  if (is_path) return std::string(name_or_path);
  const fs::path candidate = fs::path(data_dir()) / folder_of(kind) / (std::string(name_or_path) + ".yaml");
  if (fs::exists(candidate)) return candidate.string();
  std::string known;
  for (const CatalogEntry& e : list_catalog(kind)) known += (known.empty() ? "" : ", ") + e.name;
  const Origin option{"offroad", "--" + std::string(kind)};
  const Origin& at = origin != nullptr ? *origin : option;
  throw InputError(at.where, at.key, std::string(name_or_path),
                   "unknown " + std::string(kind) + " (known: " + known + "; or a path to a .yaml file)");
}

tyre::Soil read_soil(MapReader& r) {
  tyre::Soil s;
  s.name = r.required_text("name");
  r.text("description", "");
  r.text("source", "");
  r.text("shear_deformation_modulus_reason", "");
  const std::string surface = r.choice("surface", {"soft", "hard"}, "soft");
  s.is_hard = surface == "hard";
  const Rule angle_rule = Rule::between(0.0, kQuarterTurn, true, false);
  if (s.is_hard) {
    s.friction_coefficient = r.required_quantity("friction_coefficient", dim::none, Rule::between(0.0, 3.0, false, true));
    // Hard surfaces: K is the sliding distance over which rubber friction builds up (docs/models.md).
    s.shear_deformation_modulus_m = r.quantity("shear_deformation_modulus", dim::length, 0.001, Rule::positive());
    s.cohesion_Pa = 0.0;
    s.friction_angle_rad = std::atan(s.friction_coefficient);
    s.adhesion_Pa = 0.0;
    s.rubber_friction_angle_rad = s.friction_angle_rad;
    s.cohesive_modulus = 0.0;
    s.frictional_modulus = 0.0;
    r.finish();
    return s;
  }
  s.cohesion_Pa = r.required_quantity("cohesion", dim::pressure, Rule::non_negative());
  s.friction_angle_rad = r.required_quantity("friction_angle", dim::angle, angle_rule);
  s.shear_deformation_modulus_m = r.required_quantity("shear_deformation_modulus", dim::length, Rule::positive());
  s.sinkage_exponent = r.required_quantity("sinkage_exponent", dim::none, Rule::between(0.0, 3.0, false, false));
  const double n = s.sinkage_exponent;
  s.cohesive_modulus = r.required_quantity("cohesive_modulus", dim::force_per_length_pow(n + 1.0), Rule::non_negative());
  s.frictional_modulus = r.required_quantity("frictional_modulus", dim::force_per_length_pow(n + 2.0), Rule::non_negative());
  if (s.cohesive_modulus == 0.0 && s.frictional_modulus == 0.0)
    r.fail("frictional_modulus", "0", "K_c and K_phi cannot both be 0 (the soil would carry no load)");
  s.adhesion_Pa = r.quantity("adhesion", dim::pressure, s.cohesion_Pa, Rule::non_negative());
  s.rubber_friction_angle_rad = r.quantity("rubber_friction_angle", dim::angle, s.friction_angle_rad, angle_rule);
  s.unit_weight_N_per_m3 = r.quantity("unit_weight", dim::weight_density, s.unit_weight_N_per_m3, Rule::positive());
  s.surcharge_Pa = r.quantity("surcharge", dim::pressure, 0.0, Rule::non_negative());
  s.cone_index_Pa = r.quantity("cone_index", dim::pressure, 0.0, Rule::non_negative());
  r.finish();
  return s;
}

tyre::TyreSpec read_tyre(MapReader& r) {
  tyre::TyreSpec t;
  t.name = r.required_text("name");
  r.text("description", "");
  r.text("source", "");
  t.unloaded_radius_m = r.required_quantity("unloaded_radius", dim::length, Rule::positive());
  t.section_width_m = r.required_quantity("section_width", dim::length, Rule::positive());
  t.section_height_m = r.required_quantity("section_height", dim::length, Rule::positive());
  t.contact_width_m = r.required_quantity("contact_width", dim::length, Rule::positive());
  t.contact_length_m = r.required_quantity("contact_length", dim::length, Rule::positive());
  if (t.contact_length_m >= 2.0 * t.unloaded_radius_m)
    r.fail("contact_length", format_for_humans(t.contact_length_m, dim::length), "must be shorter than the diameter");
  t.longitudinal_stiffness_N_per_m3 = r.required_quantity("longitudinal_stiffness", dim::stress_per_length, Rule::positive());
  t.lateral_stiffness_N_per_m3 = r.required_quantity("lateral_stiffness", dim::stress_per_length, Rule::positive());
  t.tread_stiffness_N_per_m3 = r.quantity("tread_stiffness", dim::stress_per_length, t.lateral_stiffness_N_per_m3, Rule::positive());
  // Required: together they are the carcass's vertical stiffness for the strip models and the
  // spoke calibration's target (docs/models.md 10.6); no other tyre's figures may stand in.
  t.deflection_m = r.required_quantity("deflection", dim::length, Rule::positive());
  t.rated_load_N = r.required_quantity("rated_load", dim::force, Rule::positive());
  t.relaxation_length_m = r.quantity("relaxation_length", dim::length, t.unloaded_radius_m, Rule::positive());
  t.longitudinal_relaxation_length_m =
      r.quantity("longitudinal_relaxation_length", dim::length, 0.5 * t.relaxation_length_m, Rule::positive());

  MapReader e = r.section("empirical");
  t.empirical.lateral_force_coefficient_max =
      e.quantity("lateral_force_coefficient_max", dim::none, t.empirical.lateral_force_coefficient_max, Rule::between(0.0, 3.0, false, true));
  t.empirical.lateral_shape_factor_per_rad =
      e.quantity("lateral_shape_factor", dim::per_angle, t.empirical.lateral_shape_factor_per_rad, Rule::positive());
  t.empirical.traction_coefficient_max =
      e.quantity("traction_coefficient_max", dim::none, t.empirical.traction_coefficient_max, Rule::between(0.0, 3.0, false, true));
  t.empirical.traction_shape_factor =
      e.quantity("traction_shape_factor", dim::none, t.empirical.traction_shape_factor, Rule::positive());
  t.empirical.krick_coefficient_per_N =
      e.quantity("krick_coefficient", dim::per_force, t.empirical.krick_coefficient_per_N, Rule::non_negative());
  e.finish();

  MapReader s = r.section("spoke");
  t.spoke.radial_force_max_N_per_rad = s.quantity("radial_force_max", dim::force_per_angle, t.spoke.radial_force_max_N_per_rad, Rule::positive());
  t.spoke.radial_shape_per_m = s.quantity("radial_shape", dim::per_length, t.spoke.radial_shape_per_m, Rule::positive());
  t.spoke.circumferential_N_per_m_per_rad =
      s.quantity("circumferential_stiffness", dim::force_per_length_per_angle, t.spoke.circumferential_N_per_m_per_rad, Rule::positive());
  t.spoke.lateral_N_per_m_per_rad = s.quantity("lateral_stiffness", dim::force_per_length_per_angle, t.spoke.lateral_N_per_m_per_rad, Rule::positive());
  t.spoke.lateral_softening = s.quantity("lateral_softening", dim::none, t.spoke.lateral_softening, Rule::non_negative());
  t.spoke.lateral_softening_exponent =
      s.quantity("lateral_softening_exponent", dim::none, t.spoke.lateral_softening_exponent, Rule::positive());
  t.spoke.spacing_rad = s.quantity("spacing", dim::angle, t.spoke.spacing_rad, 
                                   Rule::between(tyre::SpokeStiffness::min_spacing_rad, tyre::SpokeStiffness::max_spacing_rad));
  s.finish();

  MapReader models = r.section("models");
  MapReader gr = models.section("grecenko");
  t.models.grecenko_shear_law = read_shear_law(gr);
  gr.finish();
  MapReader sw = models.section("schwanghart");
  t.models.schwanghart_pressure =
      sw.choice("pressure", {"parabolic", "constant"}, "parabolic") == "constant" ? tyre::PressureDistribution::constant
                                                                                 : tyre::PressureDistribution::parabolic;
  t.models.schwanghart_shear_law = read_shear_law(sw);
  t.models.schwanghart_sidewall = sw.boolean("sidewall", true);
  t.models.schwanghart_strip_count = sw.integer("strip_count", 100, 1, 10000);
  sw.finish();
  MapReader ex = models.section("extended");
  t.models.extended_strip_count = ex.integer("strip_count", 100, 1, 10000);
  ex.finish();
  MapReader em = models.section("empirical");
  t.models.empirical_combination = em.choice("combination", {"friction-ellipse", "krick-linear"}, "friction-ellipse") ==
                                           "krick-linear"
                                       ? tyre::EllipseCombination::krick_linear
                                       : tyre::EllipseCombination::friction_ellipse;
  const std::string fit =
      em.choice("mobility_fit", {"none", "gee-clough", "mcallister-cross-ply", "mcallister-radial-ply"}, "none");
  t.models.empirical_mobility_fit = fit == "gee-clough"             ? tyre::MobilityFit::gee_clough
                                    : fit == "mcallister-cross-ply" ? tyre::MobilityFit::mcallister_crossply
                                    : fit == "mcallister-radial-ply" ? tyre::MobilityFit::mcallister_radial
                                                                     : tyre::MobilityFit::none;
  em.finish();
  models.finish();
  r.finish();
  return t;
}

tyre::Soil load_soil(std::string_view name_or_path, const std::vector<Override>& overrides, const Origin* origin) {
  const std::string path = resolve_parameter_file(name_or_path, "soil", origin);
  const YAML::Node root = load_with_overrides(path, overrides);
  MapReader r(root, path, "", "soil");
  read_kind(r, "soil");
  return read_soil(r);
}

tyre::TyreSpec load_tyre(std::string_view name_or_path, const std::vector<Override>& overrides, const Origin* origin) {
  const std::string path = resolve_parameter_file(name_or_path, "tyre", origin);
  const YAML::Node root = load_with_overrides(path, overrides);
  MapReader r(root, path, "", "tyre");
  read_kind(r, "tyre");
  return read_tyre(r);
}

std::string check_file(const std::string& path) {
  const YAML::Node root = load_with_overrides(path, {});
  MapReader r(root, path);
  const std::string kind = read_kind(r, "");
  if (kind == "soil") return "soil '" + read_soil(r).name + "'";
  if (kind == "tyre") return "tyre '" + read_tyre(r).name + "'";
  if (kind == "tractor") {
    const std::string name = read_tractor(r).name;
    check_tractor_file(path);
    return "tractor '" + name + "'";
  }
  // A scenario is checked by compiling it, as a run would.
  return "scenario '" + compile_scenario(path).scenario.name + "'";
}

}  // namespace offroad::scenarios
