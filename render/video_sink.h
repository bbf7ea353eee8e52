// MP4 video (H.264, yuv420p) made by piping raw frames into ffmpeg (Debian package ffmpeg). The file
// is written under a temporary name and renamed when the video is finished; an interrupted run
// still leaves a playable MP4 of the frames so far (ffmpeg finalises the file when its input ends).
#pragma once

#include <cstdio>
#include <string>

#include "render/gl_context.h"

namespace offroad::render {

struct VideoSettings {
  std::string path;      // .mp4
  FrameSize size;
  int fps = 30;          // in [1, 240]
  int crf = 23;          // x264 quality: lower is better and larger; in [0, 51]
};

// Throws std::runtime_error with a one-line reason when ffmpeg cannot be run, before any frame.
void require_ffmpeg();

class VideoSink {
 public:
  // Starts ffmpeg. Throws std::runtime_error.
  explicit VideoSink(VideoSettings settings);
  ~VideoSink();  // finishes the video if finish() was not called
  VideoSink(const VideoSink&) = delete;
  VideoSink& operator=(const VideoSink&) = delete;

  // Appends one frame (its size must be the video's). Throws std::runtime_error if ffmpeg died.
  void write(const Frame& frame);
  // Ends the stream, waits for ffmpeg and renames the file into place. Throws if ffmpeg failed.
  void finish();

  int frames_written() const { return frames_; }

 private:
  VideoSettings settings_;
  std::string temporary_;
  FILE* pipe_ = nullptr;
  int frames_ = 0;
};

}  // namespace offroad::render
