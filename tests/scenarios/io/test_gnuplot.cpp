// gnuplot runs with an argument vector and gets its file names absolute (scenarios/gnuplot.h): no
// path, however written, reaches a shell. Paths with shell metacharacters are written as they are.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/scenarios/command.h"

namespace fs = std::filesystem;
using namespace offroad::testing;  // run_offroad, run_shell, shell_word, entries_under, ...

TEST(Gnuplot, PathsWithShellMetacharactersRunNothingAndAreWrittenLiterally) {
  const fs::path dir = scratch_dir("gnuplot-metacharacters");
  // Each would run `touch MARK` through a shell: a quote breaking out of '...', a gnuplot
  // "set output '|command'" pipe, and a gnuplot "plot '<command'" data source.
  const std::string quote_plot = "x';touch MARK;'.png";
  const std::string pipe_plot = "|touch MARK;.png";
  const std::string pipe_out = "<touch MARK;";
  const std::string in_dir = "cd " + shell_word(dir.string()) + " && " + OFFROAD_BINARY + " ";
  const std::string tyre = "tyre --load 5kN --slip 0:0.5:0.1 --alpha 0:5:1deg --out table.csv --plot ";
  EXPECT_EQ(run_shell(in_dir + tyre + shell_word(quote_plot) + " 2> err.txt"), 0);
  EXPECT_EQ(run_shell(in_dir + tyre + shell_word(pipe_plot) + " 2>> err.txt"), 0);
  EXPECT_EQ(run_shell(in_dir + "run " + shell_word(offroad::testing::shipped_scenario("step_steer")) +
                      " --set duration=0.1s --quiet --out " + shell_word(pipe_out) + " 2>> err.txt"),
            0);
  EXPECT_EQ(offroad::testing::read_text(dir / "err.txt"), "");
  EXPECT_FALSE(fs::exists(dir / "MARK"));
  EXPECT_TRUE(fs::is_regular_file(dir / quote_plot));
  EXPECT_TRUE(fs::is_regular_file(dir / pipe_plot));
  EXPECT_TRUE(fs::is_regular_file(dir / pipe_out / "plots" / "trajectory.png"));
  EXPECT_TRUE(fs::is_regular_file(dir / pipe_out / "plots" / "wheel_forces.png"));
}
