// The corpus of malformed inputs (tests/scenarios/corpus/): every file and option there is a bad
// input, and `offroad check` and `offroad run` (or the command it belongs to) must answer it with
// exit status 2, exactly one line, and nothing written. Inputs too large to commit (a 16 MiB file,
// a list of 100 001 items, a mapping of 100 001 keys) are written here, into a scratch folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/scenarios/command.h"

namespace fs = std::filesystem;
using offroad::testing::run_offroad;
using offroad::testing::scratch_dir;
using offroad::testing::write_text;

namespace {

const std::string kCorpus = std::string(OFFROAD_SOURCE_DIR) + "/tests/scenarios/corpus/";

struct Case {
  std::string args;     // after the binary; FILE is replaced by the corpus file's path, OUT by the out folder
  std::string file;     // the corpus file (or "" for options alone)
  std::string message;  // the one line; FILE is the corpus file's path
};

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

// Runs one case and checks status, message and that the out folder was not made.
void expect_bad_input(const Case& c, const fs::path& dir) {
  const fs::path out = dir / "out";
  const std::string file = c.file.empty() ? "" : kCorpus + c.file;
  const std::string args =
      replaced(replaced(c.args, "FILE", offroad::testing::shell_word(file)), "OUT", offroad::testing::shell_word(out.string()));
  const auto r = run_offroad(args, dir);
  EXPECT_EQ(r.exit_code, 2) << args;
  EXPECT_EQ(r.err, replaced(c.message, "FILE", file) + "\n") << args;
  EXPECT_EQ(r.out, "") << args;
  EXPECT_FALSE(fs::exists(out)) << args;
}

// A file the scenario commands read: `check` and `run` give the same line.
void expect_check_and_run(const std::string& file, const std::string& message, const fs::path& dir) {
  expect_bad_input({"check FILE", file, message}, dir);
  expect_bad_input({"run FILE --out OUT --quiet --no-plots", file, message}, dir);
}

}  // namespace

TEST(Corpus, DuplicateKeysInEveryKindOfFile) {
  const fs::path dir = scratch_dir("corpus-dup");
  const std::string twice = "given twice in one mapping (first at line ";
  expect_check_and_run("dup_key_scenario.yaml", "FILE:6:1: error: duration = '3 s': " + twice + "5)", dir);
  expect_check_and_run("dup_key_zone.yaml",
                       "FILE:6:38: error: terrain.zones[0].soil = 'grenville-loam-24': " + twice + "6)", dir);
  expect_bad_input({"check FILE", "dup_key_soil.yaml", "FILE:5:1: error: friction_coefficient = '0.9': " + twice + "4)"}, dir);
  expect_bad_input({"check FILE", "dup_key_tyre.yaml", "FILE:14:3: error: spoke.spacing = '2 deg': " + twice + "13)"}, dir);
  expect_bad_input({"check FILE", "dup_key_tractor.yaml", "FILE:4:1: error: mass = '3500 kg': " + twice + "3)"}, dir);
  expect_bad_input({"check FILE", "dup_key_study.yaml", "FILE:3:1: error: name = 'dup_key_study_again': " + twice + "2)"}, dir);
  expect_bad_input({"sweep FILE --out OUT --quiet", "dup_key_study.yaml",
                    "FILE:3:1: error: name = 'dup_key_study_again': " + twice + "2)"}, dir);
  expect_bad_input({"check FILE", "dup_key_grid.yaml", "FILE:6:3: error: grid.duration = '(a list)': " + twice + "5)"}, dir);
  // A parameter file named by a scenario is read by the same reader, by run as by check.
  expect_bad_input({"run " + std::string(OFFROAD_SOURCE_DIR) + "/scenarios/step_steer.yaml --set terrain.soil=FILE --out OUT --quiet --no-plots",
                    "dup_key_soil.yaml", "FILE:5:1: error: friction_coefficient = '0.9': " + twice + "4)"}, dir);
  expect_bad_input({"tyre --tyre FILE --out OUT", "dup_key_tyre.yaml",
                    "FILE:14:3: error: spoke.spacing = '2 deg': " + twice + "13)"}, dir);
}

TEST(Corpus, OneDocumentOfUtf8Text) {
  const fs::path dir = scratch_dir("corpus-doc");
  expect_check_and_run("two_documents.yaml", "FILE:6:1: error: a second YAML document: an input file holds one document", dir);
  expect_check_and_run("invalid_utf8.yaml", "FILE:3:19: error: invalid UTF-8 (byte 0xDF): input files must be UTF-8 text", dir);
}

TEST(Corpus, ValuesThatAreNotFiniteInSi) {
  const fs::path dir = scratch_dir("corpus-finite");
  const std::string beyond = "out of range: beyond the largest number (1.8e308) in SI units";
  expect_bad_input({"check FILE", "overflow_soil.yaml",
                    "FILE:3:11: error: cohesion = '1e308 MPa': " + beyond + " (a number with an optional unit of a pressure (Pa))"}, dir);
  expect_check_and_run("overflow_scenario.yaml",
                       "FILE:7:17: error: inputs.drawbar_pull = '1e308 MN': " + beyond +
                           " (a number with an optional unit of a force (N))", dir);
  expect_check_and_run("not_finite.yaml",
                       "FILE:5:11: error: duration = '.inf': not a number (a number with an optional unit of a time (s))", dir);
  expect_bad_input({"tyre --load 1e308kN --out OUT", "",
                    "offroad: error: --load = '1e308kN': " + beyond + " (values with an optional unit of a force (N))"}, dir);
  expect_bad_input({"tyre --load 1e308,1kN --out OUT", "",
                    "offroad: error: --load = '1e308,1kN': " + beyond + " (values with an optional unit of a force (N))"}, dir);
}

TEST(Corpus, TheLoaderHoldsTheModelsRules) {
  const fs::path dir = scratch_dir("corpus-rules");
  expect_bad_input({"check FILE", "spoke_spacing.yaml", "FILE:13:12: error: spoke.spacing = '0.1 deg': must be in [0.18 deg, 10 deg]"}, dir);
  // A tyre's deflection is only meaningful with the load it was measured at (the strip models'
  // carcass stiffness, the spoke calibration's target): no default may stand in for it.
  expect_bad_input({"check FILE", "no_rated_load.yaml", "FILE:1:1: error: rated_load = '(missing)': required key, a force (N)"}, dir);
  expect_bad_input({"tyre --model spoke --set \"tyre.spoke.spacing=0.1 deg\" --out OUT", "",
                    "--set tyre.spoke.spacing: error: spoke.spacing = '0.1 deg': must be in [0.18 deg, 10 deg]"}, dir);
  // The tyre model is parsed when the tractor file is read (was: "Tractor: unknown tyre model" from run, exit 1).
  const std::string models = "must be one of empirical, grecenko, schwanghart, jurkat-brady, extended, simple, spoke, \"\"";
  expect_bad_input({"check FILE", "unknown_tyre_model.yaml", "FILE:4:15: error: front.tyre_model = 'spokes': " + models}, dir);
  expect_bad_input({"run " + std::string(OFFROAD_SOURCE_DIR) + "/scenarios/step_steer.yaml --set tractor.rear.tyre_model=spokes --out OUT --quiet --no-plots",
                    "", "--set tractor.rear.tyre_model: error: rear.tyre_model = 'spokes': " + models}, dir);
  // us is a unit now: 5 us is read, and refused by the time step's rule, not as an unknown unit.
  expect_check_and_run("time_step_us.yaml", "FILE:6:12: error: time_step = '5 us': must be in [1e-05 s, 0.01 s]", dir);
  expect_bad_input({"run " + std::string(OFFROAD_SOURCE_DIR) + "/scenarios/step_steer.yaml --fps 0 --out OUT --quiet --no-plots", "",
                    "offroad: error: --fps = '0': must be in [1, 240]"}, dir);
  expect_bad_input({"tyre --model spoke --profile --load 5kN --slip=-1 --alpha 0 --out OUT", "",
                    "offroad: error: --slip = '-1': with --profile must be in (-1, 1]; at s = -1 (a locked wheel, eq. 4.9) "
                    "the soil displacement j along the patch is unbounded"}, dir);
}

TEST(Corpus, BoundsAreCheckedBeforeAllocation) {
  const fs::path dir = scratch_dir("corpus-bounds");
  expect_check_and_run("heightfield_huge.yaml",
                       "FILE:5:9: error: terrain.file = 'huge.png': a PNG of 20000 x 20000 pixels: at most 4096 x 4096", dir);
  expect_bad_input({"check FILE", "study_too_big.yaml", "FILE:5:3: error: grid = '6 keys': more than 100000 cases"}, dir);
  expect_check_and_run("long_value.yaml",
                       "FILE:5:11: error: duration = '2 " + std::string(75, 's') + "...': unknown unit '" +
                           std::string(77, 's') + "...' (a number with an optional unit of a time (s))", dir);

  // Too large to commit: written here, next to a scenario head.
  const fs::path generated = dir / "generated";
  fs::create_directories(generated);
  const std::string head = "kind: scenario\nname: big\nterrain:\n  soil: concrete-dry\nduration: 2 s\n";
  const fs::path big = generated / "big.yaml";
  write_text(big, head + "description: \"" + std::string(16u << 20, 'x') + "\"\n");
  const fs::path long_list = generated / "long_list.yaml";
  std::string items;
  for (int i = 0; i <= 100000; ++i) items += i ? ", [0, 0]" : "[0, 0]";
  write_text(long_list, head + "drivers:\n  path:\n    waypoints: [" + items + "]\n");
  const fs::path long_map = generated / "long_map.yaml";
  std::string keys;
  for (int i = 0; i <= 100000; ++i) keys += (i ? ", k" : "k") + std::to_string(i) + ": 0";
  write_text(long_map, head + "tractor_set: {" + keys + "}\n");
  struct Generated { fs::path file; std::string message; };
  const Generated cases[] = {
      {big, "FILE: error: more than 16777216 bytes (16 MiB, the limit of an input file)"},
      {long_list, "FILE:8:800017: error: drivers.path.waypoints = '(a list)': more than 100000 items (the limit of one list or mapping)"},
      {long_map, "FILE:6:1088905: error: tractor_set = '(a mapping)': more than 100000 keys (the limit of one list or mapping)"},
  };
  for (const Generated& g : cases) {
    const std::string message = replaced(g.message, "FILE", g.file.string());
    for (const std::string& command : {"check '" + g.file.string() + "'",
                                      "run '" + g.file.string() + "' --out '" + (dir / "out").string() + "' --quiet"}) {
      const auto r = run_offroad(command, dir);
      EXPECT_EQ(r.exit_code, 2) << command;
      EXPECT_EQ(r.err, message + "\n") << command;
      EXPECT_FALSE(fs::exists(dir / "out")) << command;
    }
  }
}

TEST(Corpus, MergeChecksEveryCell) {
  const fs::path dir = scratch_dir("corpus-merge");
  const std::string study = kCorpus + "small_study.yaml";
  struct MergeCase { std::string shard, message; };
  const MergeCase cases[] = {
      {"shard_cut.csv", "FILE:3:21: error: distance_m = '11.1': the file ends inside its last row (no line end): the shard is cut; run it again"},
      {"shard_bad_cell.csv", "FILE:2:21: error: distance_m = 'abc': must be empty or a number as offroad sweep writes it"},
      {"shard_bad_reason.csv",
       "FILE:2:7: error: stop_reason = 'finished': must be a stop reason of a run (end of time, stall, rollover, off course, "
       "cone hit, interrupted, numerical trouble, ground contact)"},
  };
  for (const MergeCase& c : cases) {
    const std::string shard = kCorpus + c.shard;
    const auto r = run_offroad("merge '" + study + "' '" + shard + "' --out '" + (dir / "out").string() + "' --quiet", dir);
    EXPECT_EQ(r.exit_code, 2) << c.shard;
    EXPECT_EQ(r.err, replaced(c.message, "FILE", shard) + "\n") << c.shard;
    EXPECT_FALSE(fs::exists(dir / "out")) << c.shard;
  }
}

namespace {

// "a, b, c": the names of the shipped files of a folder, sorted, as an unknown name's message lists them.
std::string shipped_names(const std::string& folder) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(std::string(OFFROAD_SOURCE_DIR) + "/scenarios/" + folder))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

}  // namespace

// What only a run found before the compile step: each is found by check as by run, at the place
// the value was written, and nothing is written.
TEST(Corpus, WhatOnlyARunFoundIsFoundByCheck) {
  const fs::path dir = scratch_dir("corpus-compile");
  const std::string step_steer = std::string(OFFROAD_SOURCE_DIR) + "/scenarios/step_steer.yaml";
  // A tyre the tractor file names: reported at its key there, not against an option nobody gave.
  const std::string unknown_tyre = "FILE:19:9: error: front.tyre = 'no-such-tyre': unknown tyre (known: " +
                                   shipped_names("tyres") + "; or a path to a .yaml file)";
  expect_bad_input({"check FILE", "tractor_unknown_tyre.yaml", unknown_tyre}, dir);
  expect_bad_input({"run " + step_steer + " --set tractor=FILE --out OUT --quiet --no-plots", "tractor_unknown_tyre.yaml",
                    unknown_tyre}, dir);
  // Inertias that leave the chassis (the whole less the front axle) without a positive principal
  // inertia: the tractor's own check, made by check on flat ground and by run on the scenario's.
  const std::string inertia = "the tractor cannot be built: the inertias leave a body with a non-positive principal inertia";
  expect_bad_input({"check FILE", "tractor_inertia.yaml",
                    "FILE: error: " + inertia + " (tyres '7.50x18-table-4.1' and '13.6-38-estimate' on soil 'sandy-loam-table-4.1')"},
                   dir);
  expect_bad_input({"run " + step_steer + " --set tractor=FILE --out OUT --quiet --no-plots", "tractor_inertia.yaml",
                    "--set tractor: error: tractor = 'FILE': " + inertia +
                        " (tyres '7.50x18-table-4.1' and '13.6-38-estimate' on soil 'concrete-dry')"},
                   dir);
  // A soil value beyond any physical range that its file's rule lets through (cohesion 1e300 kPa is
  // finite in SI): the tyre model overflows at the extremes of the tyre map's range, which the
  // compiler probes, so it is refused at the scenario's soil key (by check as by run) instead of the
  // run failing once its tyre map is built.
  const std::string beyond = "--set terrain.soil: error: terrain.soil = 'FILE': the tyre model 'spoke' of tyre "
                             "'7.50x18-table-4.1' gives a non-finite force on this soil at slip -1, slip angle 0 deg, "
                             "load 20801 N: a value of the soil or the tyre is beyond any physical range";
  expect_bad_input({"run " + step_steer + " --set terrain.soil=FILE --out OUT --quiet --no-plots", "soil_beyond_physical.yaml",
                    beyond},
                   dir);
  // A soft soil without the unloading-reloading line (k_0, A_u) on a terrain with memory, the
  // default: refused at the scenario's soil key, with the two ways out; with memory off it runs.
  const std::string no_memory = "--set terrain.soil: error: terrain.soil = 'FILE': the terrain keeps memory "
                                "(terrain.memory: on, the default) but this soil gives no unloading_modulus_slope (A_u) "
                                "nor unloading_modulus (k_0): add them to its file, or set terrain.memory: off";
  expect_bad_input({"run " + step_steer + " --set terrain.soil=FILE --out OUT --quiet --no-plots", "soil_no_unloading.yaml",
                    no_memory},
                   dir);
  {
    const std::string file = offroad::testing::shell_word(kCorpus + "soil_no_unloading.yaml");
    const std::string out = offroad::testing::shell_word((dir / "memory-off").string());
    const auto r = run_offroad("run " + step_steer + " --set terrain.soil=" + file +
                                   " --set terrain.memory=off --set duration=0.05s --out " + out + " --quiet --no-plots",
                               dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  // A zone whose edges cross has no inside.
  expect_check_and_run("bow_tie_zone.yaml",
                       "FILE:6:47: error: terrain.zones[0].polygon = '(a polygon)': edges 1 and 3 cross: a zone must be a "
                       "simple polygon (vertices in order around it)",
                       dir);
  // A soil name from a study's grid is reported at the grid's value.
  const std::string marsh = "FILE:5:32: error: terrain.soil = 'marsh': unknown soil (known: " + shipped_names("soils") +
                            "; or a path to a .yaml file)";
  expect_bad_input({"check FILE", "study_unknown_soil.yaml", marsh}, dir);
  expect_bad_input({"sweep FILE --out OUT --quiet", "study_unknown_soil.yaml", marsh}, dir);
}

// A tractor value that a scenario's tractor_set gives is reported at its place in the scenario
// file; the same key given by --set is reported against the option, which is in force over it.
TEST(Corpus, TractorSetValuesAreReportedWhereTheScenarioWritesThem) {
  const fs::path dir = scratch_dir("corpus-tractor-set");
  expect_check_and_run("tractor_set_mass.yaml", "FILE:6:9: error: tractor_set.mass = '-1 kg': must be > 0 kg", dir);
  expect_bad_input({"run FILE --set tractor.mass=-2kg --out OUT --quiet --no-plots", "tractor_set_mass.yaml",
                    "--set tractor.mass: error: mass = '-2kg': must be > 0 kg"},
                   dir);
}
