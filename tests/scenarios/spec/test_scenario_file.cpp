// Scenario files: a scenario's name becomes its output folder's name, so it follows the one rule
// for such names (scenarios/output_file.h, the study rule): refused at load, by check and run alike.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/scenarios/command.h"

namespace fs = std::filesystem;
using namespace offroad::testing;  // run_offroad, run_shell, shell_word, entries_under, ...

namespace {

// The shipped step_steer.yaml with its name (line 2, `name: step_steer`) replaced by `name_yaml`.
void write_scenario(const fs::path& file, const std::string& name_yaml) {
  std::string text = read_text(offroad::testing::shipped_scenario("step_steer"));
  const std::string line = "name: step_steer\n";
  ASSERT_EQ(text.find("kind: scenario\n" + line), 0u);
  text.replace(text.find(line), line.size(), "name: " + name_yaml + "\n");
  write_text(file, text);
}

}  // namespace

TEST(ScenarioFile, ANameThatIsNotAFileNameIsABadInputAndNothingIsWritten) {
  const fs::path dir = scratch_dir("scenario-names");
  const fs::path work = dir / "work";  // the commands run here: "../X" would be dir/X
  fs::create_directories(work);
  const std::string rule = "must be letters, digits, '.', '_' or '-', not starting with '.' (it names the output folder)";
  const std::string absolute = (dir / "abs" / "X").string();
  const std::pair<std::string, std::string> cases[] = {
      {"../X", "../X"}, {absolute, absolute}, {"\"\"", ""}, {"\"a';touch X;'\"", "a';touch X;'"}, {"'.'", "."}, {"'..'", ".."}};
  for (const auto& [yaml, value] : cases) {
    const fs::path file = work / "bad.yaml";
    write_scenario(file, yaml);
    const auto before = entries_under(dir);
    for (const std::string command : {"check", "run"}) {
      const int rc = run_shell("cd " + shell_word(work.string()) + " && " + OFFROAD_BINARY + " " + command + " " +
                               shell_word(file.string()) + (command == "run" ? " --quiet --no-plots" : "") +
                               " > /dev/null 2> ../err.txt");
      EXPECT_EQ(rc, 2) << command << " " << yaml;
      EXPECT_EQ(read_text(dir / "err.txt"), file.string() + ":2:7: error: name = '" + value + "': " + rule + "\n")
          << command;
      fs::remove(dir / "err.txt");
      EXPECT_EQ(entries_under(dir), before) << command << " " << yaml;
    }
  }
  EXPECT_FALSE(fs::exists(dir / "X"));
  EXPECT_FALSE(fs::exists(work / "X"));
}
