// Outputs are whole or not at all (scenarios/output_file.h, render/output_file.h): a path that
// exists and is not a regular file (a FIFO, a symlink, a device) or not a folder is refused before
// anything is written; a full disk is an error that leaves no file and no temporary behind; the
// output folder is made only once every output path has been checked.
#include <gtest/gtest.h>

#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "tests/scenarios/command.h"

namespace fs = std::filesystem;
using namespace offroad::testing;  // run_offroad, run_shell, shell_word, entries_under, ...

namespace {

std::string step_steer() { return shell_word(offroad::testing::shipped_scenario("step_steer")); }
const std::string kTyre = "tyre --load 5kN --slip 0:0.5:0.1 --alpha 0:5:1deg";

// A 64 kB tmpfs at `dir` while it lives (needs root): a disk that fills up.
struct SmallDisk {
  fs::path dir;
  bool mounted = false;
  explicit SmallDisk(fs::path d) : dir(std::move(d)) {
    fs::create_directories(dir);
    mounted = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") == 0;
  }
  ~SmallDisk() {
    if (mounted) ::umount(dir.c_str());
  }
};

}  // namespace

TEST(OutputFile, AnOutputPathThatIsNotARegularFileIsRefusedBeforeAnythingIsWritten) {
  const fs::path dir = scratch_dir("output-refusals");
  const std::string fifo = (dir / "table.csv").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const std::string link = (dir / "plot.png").string();
  fs::create_symlink(dir / "elsewhere.png", link);
  const auto before = entries_under(dir);

  auto r = run_offroad(kTyre + " --out " + shell_word(fifo), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "offroad: error: --out = '" + fifo + "': exists and is not a regular file (a FIFO)\n");
  r = run_offroad(kTyre + " --plot " + shell_word(link), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "offroad: error: --plot = '" + link + "': exists and is not a regular file (a symlink)\n");
  // /dev/null as the video is refused, not replaced by a regular file.
  const std::string out = (dir / "o").string();
  r = run_offroad("run " + step_steer() + " --video /dev/null --quiet --out " + shell_word(out), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "offroad: error: --video = '/dev/null': exists and is not a regular file (a device)\n");
  struct stat st {};
  ASSERT_EQ(::lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  // A FIFO as --frames, a symlink as the --out folder, and a FIFO where the time series goes.
  r = run_offroad("run " + step_steer() + " --frames " + shell_word(fifo) + " --quiet --out " + shell_word(out), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "offroad: error: --frames = '" + fifo + "': exists and is not a folder (a FIFO)\n");
  r = run_offroad("run " + step_steer() + " --quiet --out " + shell_word(link), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "offroad: error: --out = '" + link + "': exists and is not a folder (a symlink)\n");
  EXPECT_EQ(entries_under(dir), before);
  fs::create_directories(out);
  const std::string csv = out + "/timeseries.csv";
  ASSERT_EQ(::mkfifo(csv.c_str(), 0644), 0);
  r = run_offroad("run " + step_steer() + " --quiet --out " + shell_word(out), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "offroad: error: --out = '" + csv + "': exists and is not a regular file (a FIFO)\n");
  EXPECT_EQ(entries_under(fs::path(out)), (std::set<std::string>{"timeseries.csv"}));
}

TEST(OutputFile, TheOutFolderIsNotMadeBeforeTheVideoAndFramesAreChecked) {
  const fs::path dir = scratch_dir("output-folder-order");
  const std::string out = (dir / "o").string();
  auto r = run_offroad("run " + step_steer() + " --video /nonexistent-folder/v.mp4 --quiet --out " + shell_word(out), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "offroad: error: --video = '/nonexistent-folder/v.mp4': folder '/nonexistent-folder' does not exist\n");
  const std::string not_a_folder = (dir / "file").string();
  offroad::testing::write_text(not_a_folder, "x");
  r = run_offroad("run " + step_steer() + " --frames " + shell_word(not_a_folder) + " --quiet --out " + shell_word(out), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "offroad: error: --frames = '" + not_a_folder + "': exists and is not a folder (a file)\n");
  EXPECT_EQ(entries_under(dir), (std::set<std::string>{"file"}));
}

TEST(OutputFile, ARunTooShortToPlotSkipsThePlotsWithANote) {
  const fs::path dir = scratch_dir("output-short-run");
  const std::string out = (dir / "o").string();
  const auto r = run_offroad("run " + step_steer() + " --set duration=5ms --quiet --out " + shell_word(out), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "offroad: note: plots skipped: the run has 0 time-series rows, a plot needs at least 2\n");
  EXPECT_EQ(entries_under(dir), (std::set<std::string>{"o", "o/summary.yaml", "o/timeseries.csv"}));
}

TEST(OutputFile, AFullDiskIsAnErrorAndLeavesNothingBehind) {
  const fs::path dir = scratch_dir("output-full-disk");
  // Standard output onto /dev/full (no mount needed).
  EXPECT_EQ(run_shell(std::string(OFFROAD_BINARY) + " " + kTyre + " > /dev/full 2> " + shell_word((dir / "err.txt").string())), 1);
  EXPECT_EQ(read_text(dir / "err.txt"), "offroad: error: cannot write the table to standard output\n");
  fs::remove(dir / "err.txt");

  // A 64 kB tmpfs (this test needs root to mount it; it is skipped otherwise).
  const SmallDisk disk(dir / "disk");
  if (!disk.mounted) GTEST_SKIP() << "cannot mount a tmpfs (not root)";
  // A 10 s run writes about 1.7 MB of time series: the disk fills during the run.
  const std::string out = (disk.dir / "o").string();
  auto r = run_offroad("run " + step_steer() + " --set duration=10s --no-plots --quiet --out " + shell_word(out), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "offroad: error: cannot write " + out + "/timeseries.csv: No space left on device\n");
  EXPECT_EQ(entries_under(disk.dir), std::set<std::string>{});
  // A plot onto a disk that is already full: no PNG (not even an empty one), exit status 1.
  run_shell("cat /dev/zero > " + shell_word((disk.dir / "filler").string()) + " 2> /dev/null");
  const std::string png = (disk.dir / "p.png").string();
  r = run_offroad(kTyre + " --plot " + shell_word(png), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "offroad: error: cannot write " + png + ": gnuplot wrote an incomplete PNG (is the disk full?)\n");
  EXPECT_EQ(entries_under(disk.dir), std::set<std::string>{"filler"});
}
