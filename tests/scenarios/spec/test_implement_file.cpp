// Implement files and the scenario keys that mount them: the shipped files load in SI, and a bad
// implement, or one the tractor cannot carry, is one line at the key that named it, exit status 2,
// nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scenarios/spec/implement_file.h"
#include "tests/scenarios/command.h"

namespace fs = std::filesystem;
using namespace offroad::testing;

namespace {

// The shipped ploughing scenario with one line replaced, written to dir/NAME.
fs::path ploughing_with(const fs::path& dir, const std::string& name, const std::string& line, const std::string& by) {
  std::string text = read_text(shipped_scenario("ploughing"));
  const std::size_t at = text.find(line);
  EXPECT_NE(at, std::string::npos) << line;
  text.replace(at, line.size(), by);
  const fs::path file = dir / name;
  write_text(file, text);
  return file;
}

}  // namespace

TEST(ImplementFile, TheShippedPloughIsD497InSI) {
  const offroad::vehicle::ImplementSpec p = offroad::scenarios::load_implement("plough-3-furrow");
  EXPECT_EQ(p.name, "plough-3-furrow");
  EXPECT_EQ(p.draft.kind, offroad::vehicle::DrawbarKind::asabe_d497);
  // D497's mouldboard plough: A = 652 N per m of width per cm of depth, C = 5.1 per (km/h)^2.
  EXPECT_DOUBLE_EQ(p.draft.a_N_per_m2, 652.0 * 100.0);
  EXPECT_NEAR(p.draft.c_N_s2_per_m4, 5.1 * 3.6 * 3.6 * 100.0, 1.0);  // the file rounds 6609.6 to 6610
  EXPECT_DOUBLE_EQ(p.draft.depth_m, 0.18);
  // Its draft at 5 km/h in the working position: 0.70 (652 + 5.1 x 25) x 0.90 m x 18 cm.
  EXPECT_NEAR(offroad::vehicle::implement_draft_N(p, 0.0, 5.0 / 3.6), 0.70 * (652.0 + 5.1 * 25.0) * 0.90 * 18.0, 1.0);
  // Lifted by 6 cm it works 12 cm deep; lifted out of the soil it has none.
  EXPECT_NEAR(offroad::vehicle::implement_draft_N(p, 0.06, 5.0 / 3.6), 0.70 * (652.0 + 5.1 * 25.0) * 0.90 * 12.0, 1.0);
  EXPECT_EQ(offroad::vehicle::implement_draft_N(p, 0.25, 5.0 / 3.6), 0.0);
}

TEST(ImplementFile, BadImplementsAreOneLineAtTheirKey) {
  const fs::path root = scratch_dir("implement-errors");
  const fs::path dir = root / "work", io = root / "io";  // the scenario and its out folder; the command's streams
  fs::create_directories(dir);
  fs::create_directories(io);
  write_text(dir / "heavy.yaml", "kind: implement\nname: heavy\nmass: 3000 kg\ncg_distance: 2 m\n");
  write_text(dir / "negative.yaml", "kind: implement\nname: negative\nmass: -3 kg\n");
  struct Case {
    std::string line, by, message;
  };
  const Case cases[] = {
      {"implement: plough-3-furrow", "implement: nosuch",
       "FILE:15:12: error: implement = 'nosuch': unknown implement (known: front-weight-600kg, mower-2.4m, "
       "plough-3-furrow; or a path to a .yaml file)"},
      {"implement: plough-3-furrow", "implement: negative.yaml",
       (dir / "negative.yaml").string() + ":3:7: error: mass = '-3 kg': must be > 0 kg"},
      {"implement: plough-3-furrow", "implement: heavy.yaml",
       "FILE:15:12: error: implement = 'heavy.yaml': the tractor 'default-2wd' cannot carry it: what it carries "
       "lifts its front axle off level ground (front axle load -21077 N): add front ballast"},
      {"implement: plough-3-furrow", "",
       "FILE:23:14: error: draft_control.set_draft = '7000 N': draft control needs a rear implement (the "
       "scenario's implement key)"},
      {"set_draft: 7 kN", "set_draft: 7 m",
       "FILE:23:14: error: draft_control.set_draft = '7 m': unit is a length (m), expected a force (N) (a number "
       "with an optional unit of a force (N))"},
  };
  for (const Case& c : cases) {
    const fs::path file = ploughing_with(dir, "bad.yaml", c.line, c.by);
    const auto before = entries_under(dir);
    const CommandResult r = run_offroad("run " + shell_word(file.string()) + " --out " + shell_word((dir / "out").string()) +
                                            " --quiet --no-plots",
                                        io);
    std::string expected = c.message;
    if (expected.rfind("FILE", 0) == 0) expected.replace(0, 4, file.string());
    EXPECT_EQ(r.exit_code, 2) << c.by;
    EXPECT_EQ(r.err, expected + "\n");
    EXPECT_EQ(entries_under(dir), before) << c.by << ": nothing written";
  }
}
