// Videos of runs: frame count and size as asked, clear errors before the run, and a playable file
// after an interrupt.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <filesystem>
#include <string>

#include "tests/scenarios/command.h"

namespace fs = std::filesystem;
using offroad::testing::read_text;
using offroad::testing::run_offroad;
using offroad::testing::scratch_dir;
using offroad::testing::write_text;

namespace {

std::string shipped(const std::string& name) { return offroad::testing::shipped_scenario(name); }

// "frames,width,height" of the first video stream, as ffprobe counts them by decoding.
std::string probe(const fs::path& video, const fs::path& dir) {
  const fs::path out = dir / "probe.txt";
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=nb_read_frames,width,height,pix_fmt,codec_name -of csv=p=0 '" +
                          video.string() + "' > '" + out.string() + "' 2>&1";
  if (std::system(cmd.c_str()) != 0) return "ffprobe failed: " + read_text(out);
  return read_text(out);
}

}  // namespace

TEST(Video, FrameCountIsDurationTimesFpsAndTheSizeIsAsAsked) {
  const fs::path dir = scratch_dir("video");
  const fs::path video = dir / "v.mp4";
  const auto r = run_offroad("run '" + shipped("step_steer") + "' --set duration=2s --video '" + video.string() +
                                 "' --fps 30 --size 640x360 --frames '" + (dir / "frames").string() + "' --no-plots --quiet --out '" +
                                 (dir / "o").string() + "'",
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 2 s at 30 frames a second, H.264 in yuv420p.
  EXPECT_EQ(probe(video, dir), "h264,640,360,yuv420p,60\n");
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00000.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00059.png"));
  EXPECT_FALSE(fs::exists(dir / "frames" / "frame_00060.png"));
  EXPECT_NE(read_text(dir / "o" / "summary.yaml").find("frames: 60"), std::string::npos);
}

TEST(Video, ProblemsAreReportedBeforeTheRun) {
  const fs::path dir = scratch_dir("video-errors");
  const auto unwritable = run_offroad("run '" + shipped("step_steer") + "' --video /nonexistent-folder/v.mp4 --quiet --out '" +
                                          (dir / "o").string() + "'",
                                      dir);
  EXPECT_EQ(unwritable.exit_code, 2);
  EXPECT_EQ(unwritable.err, "offroad: error: --video = '/nonexistent-folder/v.mp4': folder '/nonexistent-folder' does not exist\n");
  EXPECT_FALSE(fs::exists(dir / "o" / "timeseries.csv"));
  // Without ffmpeg on the PATH.
  fs::create_directories(dir / "empty-path");
  const std::string cmd = "PATH='" + (dir / "empty-path").string() + "' " + OFFROAD_BINARY + " run '" + shipped("step_steer") +
                          "' --video '" + (dir / "v.mp4").string() + "' --no-plots --quiet --out '" + (dir / "o2").string() + "' 2> '" +
                          (dir / "err.txt").string() + "'";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
  EXPECT_EQ(read_text(dir / "err.txt"), "offroad: error: --video: ffmpeg is not installed (Debian package ffmpeg)\n");
  EXPECT_FALSE(fs::exists(dir / "v.mp4"));
  EXPECT_FALSE(fs::exists(dir / "o2" / "timeseries.csv"));
  const auto camera = run_offroad("run '" + shipped("step_steer") + "' --camera drone --quiet", dir);
  EXPECT_EQ(camera.exit_code, 2);
  EXPECT_EQ(camera.err, "offroad: error: --camera = 'drone': must be one of chase, side, top, fixed\n");
}

TEST(Video, AnInterruptedRunLeavesAPlayableVideo) {
  const fs::path dir = scratch_dir("video-interrupt");
  const fs::path video = dir / "v.mp4";
  write_text(dir / "interrupt.sh", std::string(OFFROAD_BINARY) + " run '" + shipped("step_steer") +
                                       "' --set duration=600s --video '" + video.string() +
                                       "' --size 320x180 --no-plots --quiet --out '" + (dir / "o").string() +
                                       "' & pid=$!; "
                                       // Interrupt once the encoder has begun its file (written beside the
                                       // video and renamed at the end; the tyre maps take a while to build on
                                       // a loaded machine), at most 120 s on.
                                       "for i in $(seq 1200); do compgen -G '" + video.string() +
                                       ".tmp-*' > /dev/null && break; sleep 0.1; done; "
                                       "sleep 1; kill -INT $pid; wait $pid; echo $? > '" +
                                       (dir / "rc").string() + "'\n");
  ASSERT_EQ(std::system(("bash '" + (dir / "interrupt.sh").string() + "'").c_str()), 0);
  EXPECT_EQ(read_text(dir / "rc"), "130\n");
  const std::string p = probe(video, dir);
  ASSERT_EQ(p.rfind("h264,320,180,yuv420p,", 0), 0u) << p;
  const int frames = std::stoi(p.substr(p.rfind(',') + 1));
  EXPECT_GT(frames, 0);
  // Every frame the run rendered is in the file.
  const std::string summary = read_text(dir / "o" / "summary.yaml");
  EXPECT_NE(summary.find("frames: " + std::to_string(frames) + "\n"), std::string::npos) << summary;
}

TEST(Video, AnFfmpegThatDiesIsAnErrorAndLeavesNothing) {
  const fs::path dir = scratch_dir("video-ffmpeg-dies");
  // An ffmpeg that answers -version, then reads 1000 bytes of the frames and exits 1.
  fs::create_directories(dir / "bin");
  write_text(dir / "bin" / "ffmpeg",
             "#!/bin/sh\ncase \"$*\" in *-version*) exit 0;; esac\nhead -c 1000 > /dev/null\nexit 1\n");
  fs::permissions(dir / "bin" / "ffmpeg", fs::perms::owner_all);
  const fs::path video = dir / "v.mp4";
  const std::string cmd = "PATH=" + offroad::testing::shell_word((dir / "bin").string()) + ":$PATH " + OFFROAD_BINARY +
                          " run '" + shipped("step_steer") + "' --set duration=2s --video '" + video.string() +
                          "' --size 64x64 --no-plots --quiet --out '" + (dir / "o").string() + "' 2> '" +
                          (dir / "err.txt").string() + "'";
  EXPECT_EQ(offroad::testing::run_shell(cmd), 1);  // not 141 (SIGPIPE)
  EXPECT_EQ(read_text(dir / "err.txt"), "offroad: error: ffmpeg stopped taking frames for " + video.string() + "\n");
  EXPECT_EQ(offroad::testing::entries_under(dir), (std::set<std::string>{"bin", "bin/ffmpeg", "err.txt"}));
}
