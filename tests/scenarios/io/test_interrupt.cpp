// SIGTERM ends a run like Ctrl-C (scenarios/interrupt.h): the outputs so far are whole, the video
// playable, no temporary is left, and the exit status is 128 + 15.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/scenarios/command.h"

namespace fs = std::filesystem;
using namespace offroad::testing;  // run_offroad, run_shell, shell_word, entries_under, ...

TEST(Interrupt, SigtermEndsTheRunWithWholeOutputsAndNoTemporaries) {
  const fs::path dir = scratch_dir("interrupt-term");
  const std::string video = (dir / "v.mp4").string();
  // Terminate once the encoder has begun its file (the tyre maps take a while to build on a
  // loaded machine), at most 120 s on.
  const std::string script = std::string(OFFROAD_BINARY) + " run " +
                             shell_word(offroad::testing::shipped_scenario("step_steer")) +
                             " --set duration=600s --video " + shell_word(video) +
                             " --size 320x180 --no-plots --quiet --out " + shell_word((dir / "o").string()) +
                             " 2> " + shell_word((dir / "err.txt").string()) + " & pid=$!; for i in $(seq 1200); do compgen -G " +
                             shell_word(video) + "'.tmp-*' > /dev/null && break; sleep 0.1; done; sleep 1; kill -TERM $pid; wait $pid";
  EXPECT_EQ(run_shell(script), 143);
  EXPECT_EQ(read_text(dir / "err.txt"), "");
  EXPECT_EQ(entries_under(dir), (std::set<std::string>{"err.txt", "o", "o/summary.yaml", "o/timeseries.csv", "v.mp4"}));
  const std::string summary = read_text(dir / "o" / "summary.yaml");
  EXPECT_NE(summary.find("stop_reason: interrupted\ninterrupted: true\n"), std::string::npos) << summary;
  const std::string csv = read_text(dir / "o" / "timeseries.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 1);
  EXPECT_EQ(run_shell("ffprobe -v error -select_streams v:0 -show_entries stream=codec_name -of csv=p=0 " + shell_word(video) +
                      " 2>&1 | grep -qx h264"),
            0);
}
