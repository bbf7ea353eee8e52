// The readers of the soil, tyre and tractor files are their field lists (scenarios/spec/
// field_reader.h over tyre/soil_fields.h, tyre/tyre_spec_fields.h, vehicle/tractor_spec_fields.h):
// every listed rule refuses the nearest value outside its bounds with the one-line message, --set
// reaches every key, unknown keys are refused with the keys the section knows, and choices are
// parsed into their typed values when the file is read.
#include "scenarios/spec/field_reader.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "scenarios/spec/parameter_files.h"
#include "scenarios/spec/tractor_file.h"
#include "tests/support/field_probes.h"
#include "tyre/model_registry.h"
#include "tyre/soil_fields.h"
#include "tyre/tyre_spec_fields.h"
#include "vehicle/tractor_spec_fields.h"

using namespace offroad;
using scenarios::InputError;
using scenarios::Override;

namespace {

// The message of loading with these overrides ("" when it loads).
template <class Load>
std::string error_of(Load load, const std::vector<Override>& overrides) {
  try {
    load(overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// For every field the base file's variant reads and whose rule has bounds: the nearest value
// outside each bound, given by --set PREFIX.KEY, is refused with the one-line message of the rule
// (its bound taken from the base file where it is another field's value). Returns the probes made.
template <class Spec, class Load>
int expect_every_bound_refused(const tyre::SpecFields<Spec>& all, const Spec& base, const std::string& prefix, Load load) {
  int probes = 0;
  for (const tyre::Field<Spec>& f : all.fields) {
    if (!tyre::reads(all, f, base)) continue;
    const scenarios::Rule rule = tyre::range_of(all, f, base);
    const scenarios::Dimension d = tyre::dimension_of(all, f, base);
    const std::string key = f.dotted();
    std::vector<std::string> texts;
    std::string rule_text;
    if (f.at.type == tyre::FieldType::integer) {
      texts = {std::to_string(static_cast<int>(rule.lo) - 1), std::to_string(static_cast<int>(rule.hi) + 1)};
      rule_text = "must be in [" + std::to_string(static_cast<int>(rule.lo)) + ", " + std::to_string(static_cast<int>(rule.hi)) + "]";
    } else if (f.at.type == tyre::FieldType::quantity || f.at.type == tyre::FieldType::list) {
      for (const test::BoundProbe& p : test::bound_probes(rule))
        if (!p.allowed) texts.push_back(test::exact_text(p.value) + (d == scenarios::dim::angle ? " rad" : ""));
      rule_text = (f.at.type == tyre::FieldType::list ? "every value " : "") + rule.text(d);
    }
    for (const std::string& text : texts) {
      const std::string expected = "--set " + prefix + "." + key + ": error: " + key + " = '" + text + "': " + rule_text;
      EXPECT_EQ(error_of(load, {{key, text}}), expected);
      ++probes;
    }
  }
  return probes;
}

auto soil_loader(const std::string& name) {
  return [name](const std::vector<Override>& o) { return scenarios::load_soil(name, o); };
}
auto tyre_loader(const std::string& name) {
  return [name](const std::vector<Override>& o) { return scenarios::load_tyre(name, o); };
}
auto tractor_loader(const std::string& name) {
  return [name](const std::vector<Override>& o) { return scenarios::load_tractor(name, o); };
}

}  // namespace

TEST(FieldReader, EveryBoundOfTheSoilFileIsRefusedJustOutside) {
  // Soft: 13 numbers, 16 bounds ((0, 3) and [0, 90 deg) twice have two); hard: mu's two and K's one.
  EXPECT_EQ(expect_every_bound_refused(tyre::kSoilFields, scenarios::load_soil("sandy-loam-table-4.1"), "soil",
                                       soil_loader("sandy-loam-table-4.1")),
            16);
  EXPECT_EQ(expect_every_bound_refused(tyre::kSoilFields, scenarios::load_soil("concrete-dry"), "soil",
                                       soil_loader("concrete-dry")),
            3);
}

TEST(FieldReader, EveryBoundOfTheTyreFileIsRefusedJustOutside) {
  // 12 tyre numbers, 5 empirical (two with two bounds), 7 spoke (the spacing two), 2 strip counts (two each).
  EXPECT_EQ(expect_every_bound_refused(tyre::kTyreSpecFields, scenarios::load_tyre("7.50x18-table-4.1"), "tyre",
                                       tyre_loader("7.50x18-table-4.1")),
            12 + 7 + 8 + 4);
}

TEST(FieldReader, EveryBoundOfTheTractorFileIsRefusedJustOutside) {
  const int probes = expect_every_bound_refused(vehicle::kTractorSpecFields, scenarios::load_tractor("default-2wd"),
                                                "tractor", tractor_loader("default-2wd"));
  // Body 8, two axles 4 each, front axle 9, engine 13, driveline 7, brakes 4, steering 3, hitch 1,
  // ballast 4, low speed 3, two linkages 3 each, hull 6 (a width and a height of each of its three
  // parts): a bound each for > 0 and >= 0, two for a range.
  EXPECT_EQ(probes, 8 + 2 * 4 + 9 + 13 + 7 + 4 + 3 + 1 + 4 + 3 + 2 * 3 + 6);
}

// The messages written out from the rules as the lists state them: what a user reads.
TEST(FieldReader, MessagesOfTheRulesAsWritten) {
  struct Case {
    std::function<std::string(const std::vector<Override>&)> load;
    Override set;
    std::string message;
  };
  auto soil = [](const std::string& name) {
    return [name](const std::vector<Override>& o) { return error_of(soil_loader(name), o); };
  };
  auto tyre = [](const std::vector<Override>& o) { return error_of(tyre_loader("7.50x18-table-4.1"), o); };
  auto tractor = [](const std::vector<Override>& o) { return error_of(tractor_loader("default-2wd"), o); };
  const Case cases[] = {
      {soil("sandy-loam-table-4.1"), {"friction_angle", "90 deg"},
       "--set soil.friction_angle: error: friction_angle = '90 deg': must be in [0 deg, 90 deg)"},
      {soil("sandy-loam-table-4.1"), {"cohesion", "-1 Pa"}, "--set soil.cohesion: error: cohesion = '-1 Pa': must be >= 0 Pa"},
      {soil("sandy-loam-table-4.1"), {"sinkage_exponent", "3"},
       "--set soil.sinkage_exponent: error: sinkage_exponent = '3': must be in (0, 3)"},
      {soil("concrete-dry"), {"friction_coefficient", "3.5"},
       "--set soil.friction_coefficient: error: friction_coefficient = '3.5': must be in (0, 3]"},
      {soil("concrete-dry"), {"cohesion", "4 kPa"},
       "--set soil.cohesion: error: cohesion = '4 kPa': unknown key (known: description, friction_coefficient, kind, name, "
       "shear_deformation_modulus, shear_deformation_modulus_reason, source, surface)"},
      {tyre, {"spoke.spacing", "10.5 deg"}, "--set tyre.spoke.spacing: error: spoke.spacing = '10.5 deg': must be in [0.18 deg, 10 deg]"},
      {tyre, {"empirical.traction_coefficient_max", "0"},
       "--set tyre.empirical.traction_coefficient_max: error: empirical.traction_coefficient_max = '0': must be in (0, 3]"},
      {tyre, {"models.extended.strip_count", "0"},
       "--set tyre.models.extended.strip_count: error: models.extended.strip_count = '0': must be in [1, 10000]"},
      {tyre, {"models.schwanghart.pressure", "uniform"},
       "--set tyre.models.schwanghart.pressure: error: models.schwanghart.pressure = 'uniform': must be one of parabolic, constant"},
      {tyre, {"contact_length", "0.9 m"}, "--set tyre.contact_length: error: contact_length = '0.9 m': must be shorter than the diameter"},
      {tyre, {"spoke.spcing", "2 deg"},
       "--set tyre.spoke.spcing: error: spoke.spcing = '2 deg': unknown key (known: circumferential_stiffness, lateral_softening, "
       "lateral_softening_exponent, lateral_stiffness, radial_force_max, radial_shape, spacing)"},
      {tractor, {"front_axle.mass", "3000 kg"},
       "--set tractor.front_axle.mass: error: front_axle.mass = '3000 kg': must be in (0 kg, 3000 kg)"},
      {tractor, {"cg_ahead_of_rear_axle", "2.3 m"},
       "--set tractor.cg_ahead_of_rear_axle: error: cg_ahead_of_rear_axle = '2.3 m': must be in (0 m, 2.3 m)"},
      // 2200 rpm is the rated speed of the file: 230.383 rad/s.
      {tractor, {"driveline.engine.peak_torque_speed", "2200 rpm"},
       "--set tractor.driveline.engine.peak_torque_speed: error: driveline.engine.peak_torque_speed = '2200 rpm': "
       "must be in (0 rad/s, 230.383 rad/s)"},
      {tractor, {"driveline.forward_ratios", ""},
       "--set tractor.driveline.forward_ratios: error: driveline.forward_ratios = '': at least one forward gear is needed"},
      {tractor, {"driveline.reverse_ratios", "12, 0"},
       "--set tractor.driveline.reverse_ratios: error: driveline.reverse_ratios = '12, 0': every value must be > 0"},
      {tractor, {"rear.tyre_model", "spok"},
       "--set tractor.rear.tyre_model: error: rear.tyre_model = 'spok': must be one of empirical, grecenko, schwanghart, "
       "jurkat-brady, extended, simple, spoke, \"\""},
      {tractor, {"rear.tyre_map", "always"},
       "--set tractor.rear.tyre_map: error: rear.tyre_map = 'always': must be one of auto, on, off"},
  };
  for (const Case& c : cases) EXPECT_EQ(c.load({c.set}), c.message) << c.set.path;
}

TEST(FieldReader, SetReachesNestedKeysAndKeepsTheOthers) {
  const tyre::TyreSpec shipped = scenarios::load_tyre("7.50x18-table-4.1");
  const tyre::TyreSpec t = scenarios::load_tyre(
      "7.50x18-table-4.1", {{"spoke.spacing", "2 deg"}, {"models.grecenko.shear_law", "bilinear"}, {"relaxation_length", "0.5 m"}});
  EXPECT_DOUBLE_EQ(t.spoke.spacing_rad, 2.0 * 3.141592653589793 / 180.0);
  EXPECT_EQ(t.models.grecenko_shear_law, tyre::ShearLaw::bilinear);
  EXPECT_EQ(t.relaxation_length_m, 0.5);
  EXPECT_EQ(t.spoke.radial_force_max_N_per_rad, shipped.spoke.radial_force_max_N_per_rad);
  // A default from another field follows that field, and one given stays.
  EXPECT_EQ(t.longitudinal_relaxation_length_m, shipped.longitudinal_relaxation_length_m);

  const tyre::Soil s = scenarios::load_soil("sandy-loam-table-4.1", {{"cohesion", "6 kPa"}});
  EXPECT_EQ(s.cohesion_Pa, 6e3);
  EXPECT_EQ(s.adhesion_Pa, 6e3);  // adhesion is not in the file: it defaults to the cohesion

  const vehicle::TractorSpec d = scenarios::load_tractor("default-2wd", {{"driveline.engine.rated_speed", "2000 rpm"}});
  EXPECT_NEAR(d.driveline.engine.rated_speed_radps, 2000.0 * 2.0 * 3.141592653589793 / 60.0, 1e-12);
}

TEST(FieldReader, TyreModelIsParsedIntoTheRegistrysEntry) {
  const vehicle::TractorSpec shipped = scenarios::load_tractor("default-2wd");
  EXPECT_EQ(shipped.front.tyre_model, nullptr);  // "": the default model
  EXPECT_EQ(shipped.rear.tyre_model, nullptr);
  const vehicle::TractorSpec set = scenarios::load_tractor("default-2wd", {{"front.tyre_model", "extended"}});
  EXPECT_EQ(set.front.tyre_model, tyre::find_model("extended"));
  EXPECT_EQ(set.rear.tyre_model, nullptr);
  for (const tyre::ModelInfo& m : tyre::registered_models())
    EXPECT_EQ(scenarios::load_tractor("default-2wd", {{"rear.tyre_model", std::string(m.name)}}).rear.tyre_model, &m);
}
