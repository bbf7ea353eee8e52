// The video sink (render/video_sink.h): a video is whole or absent; a sink that took no frame, or
// that goes without finish() (a failed run), leaves no file and no temporary.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "render/video_sink.h"

namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("offroad-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

offroad::render::VideoSettings settings(const fs::path& path) {
  offroad::render::VideoSettings s;
  s.path = path.string();
  s.size = {64, 64};
  return s;
}

offroad::render::Frame gray_frame() {
  offroad::render::Frame frame;
  frame.width = 64;
  frame.height = 64;
  frame.rgb.assign(64 * 64 * 3, 128);
  return frame;
}

}  // namespace

TEST(VideoSink, WithoutFramesOrWithoutFinishThereIsNoVideo) {
  const fs::path dir = fresh_dir("video-sink");
  {
    offroad::render::VideoSink sink(settings(dir / "empty.mp4"));
    EXPECT_FALSE(sink.finish());
  }
  {
    offroad::render::VideoSink sink(settings(dir / "abandoned.mp4"));
    sink.write(gray_frame());
  }  // destroyed without finish(): the run failed
  {
    offroad::render::VideoSink sink(settings(dir / "whole.mp4"));
    sink.write(gray_frame());
    EXPECT_TRUE(sink.finish());
  }
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"whole.mp4"});
  fs::remove_all(dir);
}
