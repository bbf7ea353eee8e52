// `offroad tyre`, `offroad list`, `offroad check` as a user runs them: outputs, and the one-line
// error for each kind of bad input (exit status 2, nothing written).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/scenarios/command.h"

using offroad::testing::entries_under;
using offroad::testing::run_offroad;
using offroad::testing::scratch_dir;
using offroad::testing::write_text;
namespace fs = std::filesystem;

namespace {

const std::string kSoilBody =
    "kind: soil\n"
    "name: test-loam\n"
    "cohesion: 4 kPa\n"
    "friction_angle: 29 deg\n"
    "shear_deformation_modulus: 0.029 m\n"
    "sinkage_exponent: 0.9\n"
    "cohesive_modulus: 1.72 kN/m^1.9\n"
    "frictional_modulus: 1515 kN/m^2.9\n";

// Runs `offroad tyre` on a soil file with `body` and expects exit 2, exactly `message` (with FILE
// standing for the soil file's path) on stderr, and no CSV written.
void expect_soil_error(const std::string& test, const std::string& body, const std::string& message) {
  const fs::path dir = scratch_dir(test);
  const fs::path soil = dir / "soil.yaml";
  write_text(soil, body);
  const fs::path csv = dir / "out.csv";
  const auto r = run_offroad("tyre --soil '" + soil.string() + "' --out '" + csv.string() + "'", dir);
  std::string expected = message;
  expected.replace(expected.find("FILE"), 4, soil.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, expected + "\n");
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_EQ(r.out, "");
}

// The lines of a CSV text after its header.
std::vector<std::string> rows_of(const std::string& csv) {
  std::vector<std::string> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) rows.push_back(line);
  return rows;
}

// The first and the last field of a row (the model and the soil; shipped names hold no comma).
std::pair<std::string, std::string> model_and_soil(const std::string& row) {
  return {row.substr(0, row.find(',')), row.substr(row.rfind(',') + 1)};
}

// "a, b, c" of the shipped soils, read from their folder (the catalogue is a file per soil, named
// for it), as an unknown name's message lists them.
std::string shipped_soil_names() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(OFFROAD_SOURCE_DIR) / "scenarios" / "soils"))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

TEST(TyreCommand, WritesTheDocumentedCsv) {
  const fs::path dir = scratch_dir("csv");
  const fs::path csv = dir / "t.csv";
  const auto r = run_offroad("tyre --model extended --load 5.2kN --slip=-0.1,0,0.1 --alpha 0,10deg --out '" + csv.string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = offroad::testing::read_text(csv);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "model,load_N,slip,slip_angle_deg,Fx_N,Fy_N,Fz_N,Mz_Nm,rolling_resistance_N,sinkage_m,contact_length_m,axle_torque_Nm,"
            "soil");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 3 * 2);
  // Zero slip and slip angle: no shear force and no axle torque; the net Fx is the compaction
  // resistance, Bekker's 251.25 N at the plate sinkage of 33.0 mm (tests/tyre/test_compaction.cpp);
  // the extended model defines no Mz: empty.
  EXPECT_NE(text.find("\nextended,5200,0,0,-251.25"), std::string::npos) << text;
  EXPECT_NE(text.find(",0,5200,,251.25"), std::string::npos) << text;
  EXPECT_NE(text.find(",0.36,0,sandy-loam-table-4.1\n"), std::string::npos) << text;
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos);
}

TEST(TyreCommand, StandardOutputWhenNoFileIsGiven) {
  const fs::path dir = scratch_dir("stdout");
  const auto r = run_offroad("tyre --model schwanghart --slip 0 --alpha 5deg", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, 6), "model,");
  // Schwanghart's model has no longitudinal force: the Fx column is empty.
  EXPECT_NE(r.out.find("\nschwanghart,5200,0,5,,"), std::string::npos) << r.out;
}

TEST(TyreCommand, DrawsThePlot) {
  const fs::path dir = scratch_dir("plot");
  const fs::path png = dir / "t.png";
  const auto r = run_offroad("tyre --model grecenko --slip=-0.5:0.5:0.25 --alpha 0:30:10deg --plot '" + png.string() + "' --out '" +
                                 (dir / "t.csv").string() + "'",
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string bytes = offroad::testing::read_text(png);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
}

TEST(TyreCommand, MalformedYaml) {
  const fs::path dir = scratch_dir("malformed");
  const fs::path soil = dir / "soil.yaml";
  write_text(soil, "kind: soil\ncohesion: [4 kPa\n");
  const auto r = run_offroad("tyre --soil '" + soil.string() + "' --out '" + (dir / "o.csv").string() + "'", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind(soil.string() + ":3:1: error: YAML syntax: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  EXPECT_FALSE(fs::exists(dir / "o.csv"));
}

TEST(TyreCommand, UnknownKeyInAFile) {
  expect_soil_error("unknown-key", kSoilBody + "colour: brown\n",
                    "FILE:9:1: error: colour = 'brown': unknown key (known: adhesion, cohesion, cohesive_modulus, cone_index, "
                    "description, friction_angle, frictional_modulus, kind, name, rubber_friction_angle, "
                    "shear_deformation_modulus, shear_deformation_modulus_reason, sinkage_exponent, source, surcharge, "
                    "surface, unit_weight, unloading_modulus, unloading_modulus_slope, unloading_source)");
}

TEST(TyreCommand, NegativeValueInAFile) {
  std::string body = kSoilBody;
  body.replace(body.find("4 kPa"), 5, "-4 kPa");
  expect_soil_error("negative", body, "FILE:3:11: error: cohesion = '-4 kPa': must be >= 0 Pa");
}

TEST(TyreCommand, NonNumericValueInAFile) {
  std::string body = kSoilBody;
  body.replace(body.find("0.029 m"), 7, "firm");
  expect_soil_error("non-numeric", body,
                    "FILE:5:28: error: shear_deformation_modulus = 'firm': not a number (a number with an optional unit "
                    "of a length (m))");
}

TEST(TyreCommand, UnknownUnitInAFile) {
  std::string body = kSoilBody;
  body.replace(body.find("4 kPa"), 5, "4 kPaa");
  expect_soil_error("unknown-unit", body,
                    "FILE:3:11: error: cohesion = '4 kPaa': unknown unit 'kPaa' (a number with an optional unit of a "
                    "pressure (Pa))");
}

TEST(TyreCommand, WrongDimensionInAFile) {
  std::string body = kSoilBody;
  body.replace(body.find("1515 kN/m^2.9"), 13, "1515 kN/m^3");
  expect_soil_error("dimension", body,
                    "FILE:8:21: error: frictional_modulus = '1515 kN/m^3': unit is N/m^3, expected N/m^2.9 (a number "
                    "with an optional unit of N/m^2.9)");
}

TEST(TyreCommand, MissingRequiredKey) {
  std::string body = kSoilBody;
  body.erase(body.find("cohesion: 4 kPa\n"), 16);
  expect_soil_error("missing", body, "FILE:1:1: error: cohesion = '(missing)': required key, a pressure (Pa)");
}

// --history takes two or three values in their ranges; each mistake is one line, exit status 2.
TEST(TyreCommand, HistoryIsCheckedLikeAnyValue) {
  const fs::path dir = scratch_dir("history");
  const std::string out = " --out '" + (dir / "o.csv").string() + "'";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"'41 mm'", "offroad: error: --history = '41 mm': give 'DEEPEST, PRESSURE' or 'DEEPEST, PRESSURE, SHARE' (the share of the width, (0, 1])"},
      {"'1e300 m, 1 kPa'", "offroad: error: --history = '1e300 m, 1 kPa': 1e+300 m must be in (0 m, 2 m]"},
      {"'41 mm, 1e30 kPa'", "offroad: error: --history = '41 mm, 1e30 kPa': 1e+33 Pa must be in (0 Pa, 1e+08 Pa]"},
      {"'41 mm, 86 kPa, 0'", "offroad: error: --history = '41 mm, 86 kPa, 0': 0 must be in (0, 1]"},
  };
  for (const auto& [value, message] : cases) {
    const auto r = run_offroad("tyre --load 5kN --slip 0.1 --alpha 0 --history " + value + out, dir);
    EXPECT_EQ(r.exit_code, 2) << value;
    EXPECT_EQ(r.err, message + "\n") << value;
    EXPECT_FALSE(fs::exists(dir / "o.csv")) << value;
  }
  const auto ok = run_offroad("tyre --load 5kN --slip 0.1 --alpha 0 --history '41 mm, 86 kPa'" + out, dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(TyreCommand, UnknownModelName) {
  const fs::path dir = scratch_dir("model");
  const auto r = run_offroad("tyre --model magic --out '" + (dir / "o.csv").string() + "'", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("offroad: error: --model = 'magic': unknown model (known: empirical, grecenko, ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o.csv"));
}

TEST(TyreCommand, UnknownSoilName) {
  const fs::path dir = scratch_dir("soil-name");
  const auto r = run_offroad("tyre --soil mud --out '" + (dir / "o.csv").string() + "'", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("offroad: error: --soil = 'mud': unknown soil (known: asphalt-dry, ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o.csv"));
}

TEST(TyreCommand, BadValuesOnTheCommandLine) {
  const fs::path dir = scratch_dir("cli-values");
  struct Case { std::string args, message; };
  const Case cases[] = {
      {"--load 5.2kNN", "offroad: error: --load = '5.2kNN': unknown unit 'kNN' (values with an optional unit of a force (N))"},
      {"--load=-5kN", "offroad: error: --load = '-5kN': -5000 N must be > 0 N"},
      {"--slip 1.5", "offroad: error: --slip = '1.5': 1.5 must be in [-1, 1]"},
      {"--alpha 0:45:5", "offroad: error: --alpha = '0:45:5': 286.479 deg must be in (-90 deg, 90 deg) (a bare number is "
                         "in radians; write 'deg' for degrees)"},
      {"--set soil.cohesion=-4kPa", "--set soil.cohesion: error: cohesion = '-4kPa': must be >= 0 Pa"},
      {"--set tyre.contact_widht=0.2m", "--set tyre.contact_widht: error: contact_widht = '0.2m': unknown key (known: "
                                        "contact_length, contact_width, deflection, description, empirical, kind, "
                                        "lateral_stiffness, longitudinal_relaxation_length, longitudinal_stiffness, "
                                        "models, name, rated_load, relaxation_length, section_height, section_width, source, spoke, "
                                        "tread_stiffness, unloaded_radius)"},
      {"--set wheel.x=1", "offroad: error: --set = 'wheel.x=1': prefix 'wheel' must be tyre or soil"},
  };
  for (const Case& c : cases) {
    const auto r = run_offroad("tyre " + c.args + " --out '" + (dir / "o.csv").string() + "'", dir);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(r.err, c.message + "\n") << c.args;
    EXPECT_FALSE(fs::exists(dir / "o.csv")) << c.args;
  }
}

TEST(TyreCommand, UnwritableOutputIsRefusedBeforeWork) {
  const fs::path dir = scratch_dir("unwritable");
  const auto r = run_offroad("tyre --out /nonexistent-folder/o.csv", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "offroad: error: --out = '/nonexistent-folder/o.csv': folder '/nonexistent-folder' does not exist\n");
}

TEST(ListAndCheck, ListsModelsSoilsAndTyres) {
  const fs::path dir = scratch_dir("list");
  const auto models = run_offroad("list models", dir);
  ASSERT_EQ(models.exit_code, 0);
  // One line a model: its name, padded, then its summary.
  for (const char* m : {"empirical", "grecenko", "schwanghart", "jurkat-brady", "extended"}) {
    const std::string line_start = std::string(m) + std::string(14 - std::string(m).size(), ' ') + " ";
    EXPECT_TRUE(models.out.rfind(line_start, 0) == 0 || models.out.find("\n" + line_start) != std::string::npos) << m;
  }
  const auto soils = run_offroad("list soils", dir);
  EXPECT_NE(soils.out.find("sandy-loam-table-4.1"), std::string::npos);
  EXPECT_NE(soils.out.find("concrete-dry"), std::string::npos);
  const auto bad = run_offroad("list cars", dir);
  EXPECT_EQ(bad.exit_code, 2);
}

TEST(ListAndCheck, CheckNamesWhatItValidated) {
  const fs::path dir = scratch_dir("check");
  const std::string file = std::string(OFFROAD_SOURCE_DIR) + "/scenarios/soils/sandy-loam-table-4.1.yaml";
  const auto ok = run_offroad("check '" + file + "'", dir);
  EXPECT_EQ(ok.exit_code, 0);
  EXPECT_EQ(ok.out, file + ": ok (soil 'sandy-loam-table-4.1')\n");
  write_text(dir / "nokind.yaml", "name: x\n");
  const auto bad = run_offroad("check '" + (dir / "nokind.yaml").string() + "'", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, (dir / "nokind.yaml").string() + ":1:1: error: kind = '(missing)': required key, one of soil, tyre, tractor, implement, trailer, scenario\n");
}

TEST(TyreProfile, WritesOneRowPerSpokeInContact) {
  const fs::path dir = scratch_dir("profile");
  const fs::path csv = dir / "p.csv", png = dir / "p.png";
  const auto r = run_offroad("tyre --model spoke --profile --slip 0.1 --alpha 10deg --load 5.2kN --out '" + csv.string() +
                                 "' --plot '" + png.string() + "'",
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = offroad::testing::read_text(csv);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "x_m,theta_deg,fx_N,fy_N,fz_N,fg_N,fs_N,eta_x_m,eta_y_m,radial_deflection_m,jx_m,jy_m,j_m,sinkage_m");
  // Spokes are 1 deg apart; a 7.50 x 18 tyre on Table 4.1 soil at 5.2 kN has a contact of some
  // 0.25 m, i.e. 30-40 spokes (docs/models.md); at least a dozen in any case.
  const auto rows = std::count(text.begin(), text.end(), '\n') - 1;
  EXPECT_GE(rows, 12);
  EXPECT_LE(rows, 90);  // never more than a quarter turn of spokes
  EXPECT_EQ(offroad::testing::read_text(png).substr(1, 3), "PNG");
}

TEST(TyreProfile, StaticTyreProfileIsSymmetric) {
  const fs::path dir = scratch_dir("profile-static");
  const auto r = run_offroad("tyre --model simple --profile --static --slip 0 --alpha 0 --load 5.2kN", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> x;
  while (std::getline(in, line)) x.push_back(std::stod(line.substr(0, line.find(','))));
  ASSERT_GE(x.size(), 4u);
  EXPECT_NEAR(x.front(), -x.back(), 1e-9);  // fore and aft ends mirror each other (Fig. 7.1)
}

TEST(TyreProfile, ModelsWithoutProfilesAndListsAreRefused) {
  const fs::path dir = scratch_dir("profile-errors");
  const auto a = run_offroad("tyre --model extended --profile --slip 0.1 --alpha 10deg", dir);
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_EQ(a.err, "offroad: error: --profile: model 'extended' has no per-spoke profile (spoke, simple do)\n");
  const auto b = run_offroad("tyre --model spoke --profile --slip 0,0.1 --alpha 10deg", dir);
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_EQ(b.err, "offroad: error: --profile: takes one value each of --load, --slip and --alpha (got 1, 2, 1)\n");
  const auto c = run_offroad("tyre --model spoke --static", dir);
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_EQ(c.err, "offroad: error: --static: goes with --profile\n");
}

// Several models on several soils: one table, model outermost, then soil, and each model on each
// soil gives exactly the rows, byte for byte, that its own run gives.
TEST(TyreComparison, CombinedCsvIsTheSingleRunsRowForRow) {
  const fs::path dir = scratch_dir("compare-csv");
  const std::string grid = " --load 3,5.2kN --slip=-0.2,0,0.3 --alpha 0,5,20deg";
  const std::vector<std::string> models = {"spoke", "extended"}, soils = {"sandy-loam-table-4.1", "lean-clay-22-wes"};
  const fs::path all_csv = dir / "all.csv";
  const auto all = run_offroad("tyre --model spoke,extended --soil sandy-loam-table-4.1,lean-clay-22-wes" + grid +
                                   " --out '" + all_csv.string() + "'",
                               dir);
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const std::string all_text = offroad::testing::read_text(all_csv);
  const std::vector<std::string> all_rows = rows_of(all_text);
  ASSERT_EQ(all_rows.size(), 2u * 2u * (2u * 3u * 3u));

  // The order of the blocks: model outermost, then soil, as given.
  std::vector<std::pair<std::string, std::string>> blocks;
  for (const std::string& row : all_rows)
    if (blocks.empty() || blocks.back() != model_and_soil(row)) blocks.push_back(model_and_soil(row));
  const std::vector<std::pair<std::string, std::string>> expected_blocks = {
      {"spoke", "sandy-loam-table-4.1"}, {"spoke", "lean-clay-22-wes"},
      {"extended", "sandy-loam-table-4.1"}, {"extended", "lean-clay-22-wes"}};
  EXPECT_EQ(blocks, expected_blocks);

  for (const std::string& m : models) {
    for (const std::string& soil : soils) {
      const fs::path one_csv = dir / (m + "-" + soil + ".csv");
      const auto one = run_offroad("tyre --model " + m + " --soil " + soil + grid + " --out '" + one_csv.string() + "'", dir);
      ASSERT_EQ(one.exit_code, 0) << one.err;
      const std::string one_text = offroad::testing::read_text(one_csv);
      EXPECT_EQ(one_text.substr(0, one_text.find('\n')), all_text.substr(0, all_text.find('\n')));
      std::vector<std::string> filtered;
      for (const std::string& row : all_rows)
        if (model_and_soil(row) == std::make_pair(m, soil)) filtered.push_back(row);
      EXPECT_EQ(filtered, rows_of(one_text)) << m << " on " << soil;
    }
  }
}

TEST(TyreComparison, DrawsTheOverlay) {
  const fs::path dir = scratch_dir("compare-plot");
  const fs::path png = dir / "c.png";
  const auto r = run_offroad("tyre --model grecenko,schwanghart --soil sandy-loam-table-4.1,dry-sand-lll --load 3,6kN "
                             "--slip=-0.5:0.5:0.25 --alpha 0:30:10deg --plot '" + png.string() + "' --out '" +
                                 (dir / "c.csv").string() + "'",
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(offroad::testing::read_text(png).substr(1, 3), "PNG");
}

// Every name is checked, and every model built on every soil, before anything is computed: a bad
// name anywhere in a list is one line naming it, exit status 2, and no file.
TEST(TyreComparison, BadListsAreRefusedBeforeWork) {
  const fs::path dir = scratch_dir("compare-errors");
  struct Case { std::string args, message; };
  const Case cases[] = {
      {"--model spoke,magic,extended",
       "offroad: error: --model = 'magic': unknown model (known: empirical, grecenko, schwanghart, jurkat-brady, extended, "
       "simple, spoke)"},
      {"--model spoke,extended --soil sandy-loam-table-4.1,mud",
       "offroad: error: --soil = 'mud': unknown soil (known: " + shipped_soil_names() + "; or a path to a .yaml file)"},
      // The simple model's tangential spoke spring is C'x b R (spacing) (tyre/simple.cpp): with the
      // smallest positive double for C'x the product underflows to 0, which that model refuses
      // although the tyre file's rule (C'x > 0) holds. The spoke model, first in the list, does not
      // use C'x and is built; the refusal still comes before any work.
      {"--model spoke,simple --soil sandy-loam-table-4.1,lean-clay-22-wes --set tyre.longitudinal_stiffness=4.9e-324",
       "offroad: error: --model = 'simple': simple model: circumferential_stiffness_N_per_m = 0: must be > 0 "
       "(tyre '7.50x18-table-4.1', soil 'sandy-loam-table-4.1')"},
      {"--model spoke,,extended", "offroad: error: --model = 'spoke,,extended': a comma list of names, none of them empty"},
      // A soil override that one soil of the list cannot take says which.
      {"--soil lete-sand,concrete-dry --set soil.cohesion=5kPa",
       "--set soil.cohesion: error: cohesion = '5kPa': unknown key (known: description, friction_coefficient, kind, name, "
       "shear_deformation_modulus, shear_deformation_modulus_reason, source, surface) (soil 'concrete-dry')"},
      {"--soil sandy-loam-table-4.1,", "offroad: error: --soil = 'sandy-loam-table-4.1,': a comma list of names, none of them empty"},
      {"--model spoke,extended,spoke", "offroad: error: --model = 'spoke': model 'spoke' is in the list twice"},
      {"--soil lean-clay-22-wes,dry-sand-lll,lean-clay-22-wes",
       "offroad: error: --soil = 'lean-clay-22-wes': soil 'lean-clay-22-wes' is in the list twice (the soil column tells "
       "soils apart by name)"},
      {"--model spoke,simple --profile --slip 0.1 --alpha 10deg",
       "offroad: error: --profile: takes one name each of --model and --soil (got 2, 1); lists of them go to the table "
       "without --profile"},
      {"--model spoke --soil sandy-loam-table-4.1,lean-clay-22-wes --profile --slip 0.1 --alpha 10deg",
       "offroad: error: --profile: takes one name each of --model and --soil (got 1, 2); lists of them go to the table "
       "without --profile"},
  };
  for (const Case& c : cases) {
    const auto r = run_offroad("tyre " + c.args + " --out '" + (dir / "o.csv").string() + "' --plot '" +
                                   (dir / "o.png").string() + "'",
                               dir);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(r.err, c.message + "\n") << c.args;
    EXPECT_EQ(r.out, "") << c.args;
    EXPECT_TRUE(entries_under(dir).empty()) << c.args;
  }
}

// A plot with no panel (the simple model defines Fz and Fx only, and one slip makes Fx a dot) is
// bad input like any other: refused with nothing written, the table included.
TEST(TyreComparison, APlotWithNothingToDrawIsRefused) {
  const fs::path dir = scratch_dir("plot-empty");
  const fs::path png = dir / "e.png";
  const auto r = run_offroad("tyre --model simple --slip 0 --alpha 0:45:5deg --plot '" + png.string() + "' --out '" +
                                 (dir / "e.csv").string() + "'",
                             dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "offroad: error: --plot = '" + png.string() +
                       "': nothing to draw: a panel draws a force the model defines over more than one slip or slip "
                       "angle (or load, for one model on one soil)\n");
  EXPECT_TRUE(entries_under(dir).empty());
}

// A soil file whose name holds a comma is one quoted field of the soil column (RFC 4180), and the
// columns before it are as they were.
TEST(TyreComparison, SoilColumnQuotesAFreeTextName) {
  const fs::path dir = scratch_dir("compare-quote");
  const fs::path soil = dir / "soil.yaml";
  std::string body = kSoilBody;
  body.replace(body.find("name: test-loam"), 15, "name: loam, wet \"B\"");
  write_text(soil, body);
  const auto r = run_offroad("tyre --model grecenko --soil '" + soil.string() + "' --load 5.2kN --slip 0 --alpha 0", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> rows = rows_of(r.out);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].substr(rows[0].size() - 18), ",\"loam, wet \"\"B\"\"\"") << rows[0];
}

// A solver's failure names the model and the soil it happened on; the outputs are still written.
// The spoke model reports no_bracket when the soil cannot carry the load before the rut reaches
// its entry-angle limit (docs/models.md); 15 kN on the 7.50 x 18 tyre is past that on the WES lean
// clay at 32 % moisture and within it on the seed's sandy loam (tests/scenarios/spec/
// test_parameter_files.cpp lists the soils that carry 15 kN).
TEST(TyreComparison, SolverFailuresNameTheModelAndTheSoil) {
  const fs::path dir = scratch_dir("compare-failure");
  const fs::path csv = dir / "f.csv";
  const auto r = run_offroad("tyre --model spoke,extended --soil sandy-loam-table-4.1,lean-clay-32-wes --load 15kN --slip 0 "
                             "--alpha 0 --out '" + csv.string() + "'",
                             dir);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err,
            "offroad: warning: spoke on soil lean-clay-32-wes: root not bracketed at load 15000 N, slip 0, slip angle 0 deg\n"
            "offroad: 1 of 4 points reported a solver failure\n");
  EXPECT_EQ(rows_of(offroad::testing::read_text(csv)).size(), 4u);
}
