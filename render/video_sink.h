// MP4 video (H.264, yuv420p) made by piping raw frames into ffmpeg (Debian package ffmpeg). The file
// is written under a temporary name and renamed when the video is finished; an interrupted run
// still leaves a playable MP4 of the frames so far (ffmpeg finalises the file when its input ends).
#pragma once

#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/gl_context.h"

namespace offroad::render {

struct VideoSettings {
  std::string path;      // .mp4
  FrameSize size;
  int fps = 30;          // in [1, 240]
  int crf = 23;          // x264 quality: lower is better and larger; in [0, 51]
  bool smooth_edges = false;  // apply the edge filter (render/edge_filter.h) to each frame first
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

  // Appends one frame (its size must be the video's). The frame is copied and handed to the sink's
  // own thread, which filters it (when asked) and feeds ffmpeg while the caller draws the next one;
  // frames keep their order. Throws std::runtime_error if ffmpeg died.
  void write(const Frame& frame);
  // Ends the stream, waits for ffmpeg and renames the file into place. Throws if ffmpeg failed.
  void finish();

  int frames_written() const { return frames_; }

 private:
  void feed();  // the sink's thread

  VideoSettings settings_;
  std::string temporary_;
  FILE* pipe_ = nullptr;
  int frames_ = 0;
  // Hand-over between write() and feed(): one frame waiting, one being encoded.
  std::mutex mutex_;
  std::condition_variable changed_;
  Frame waiting_, encoding_, filtered_;
  std::vector<float> luma_;
  bool has_waiting_ = false, closing_ = false, failed_ = false;
  std::thread thread_;
};

}  // namespace offroad::render
