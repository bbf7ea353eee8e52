// The hull keys of a tractor file (hull.bonnet, hull.mudguards, hull.rops) and the scenario's
// stop.rollover_to_ground_contact: a bad value is one line with file, line, column, key, value and
// rule, and `offroad check` exits 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/scenarios/command.h"

namespace fs = std::filesystem;
using offroad::testing::run_offroad;
using offroad::testing::scratch_dir;
using offroad::testing::write_text;

namespace {

struct Case {
  std::string text, message;
};

void expect_messages(const std::string& test, const Case (&cases)[5]) {
  const fs::path dir = scratch_dir(test);
  int k = 0;
  for (const Case& c : cases) {
    const std::string name = "f" + std::to_string(k++) + ".yaml";
    write_text(dir / name, c.text);
    const auto r = run_offroad("check '" + (dir / name).string() + "'", dir);
    EXPECT_EQ(r.exit_code, 2) << c.text;
    EXPECT_EQ(r.err, (dir / name).string() + c.message + "\n") << c.text;
  }
}

}  // namespace

TEST(HullKeys, BadValuesAreOneLineErrorsAtTheirPlace) {
  const std::string head = "kind: tractor\nname: x\nhull:\n";
  const Case cases[5] = {
      {head + "  rops:\n    height: -2 m\n", ":5:13: error: hull.rops.height = '-2 m': must be > 0 m"},
      {head + "  mudguards:\n    width: 0 m\n", ":5:12: error: hull.mudguards.width = '0 m': must be > 0 m"},
      {head + "  bonnet:\n    x: far\n", ":5:8: error: hull.bonnet.x = 'far': not a number (a number with an optional unit of a length (m))"},
      {head + "  rops:\n    hieght: 2 m\n", ":5:5: error: hull.rops.hieght = '2 m': unknown key (known: height, width, x)"},
      {"kind: scenario\nname: s\nduration: 1 s\nstop:\n  rollover_to_ground_contact: maybe\n",
       ":5:31: error: stop.rollover_to_ground_contact = 'maybe': must be true or false"},
  };
  expect_messages("hull-keys", cases);
}
