#include "render/video_sink.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

namespace offroad::render {

namespace {
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

void require_ffmpeg() {
  if (std::system("ffmpeg -hide_banner -version > /dev/null 2>&1") != 0)
    throw std::runtime_error("ffmpeg is not installed (Debian package ffmpeg)");
}

VideoSink::VideoSink(VideoSettings settings) : settings_(std::move(settings)) {
  temporary_ = settings_.path + ".tmp-" + std::to_string(::getpid()) + ".mp4";
  // Raw RGB frames in, H.264 out; yuv420p plays everywhere. "-movflags +faststart" would rewrite
  // the file at the end, which an interrupted run cannot wait for, so it is not used. ffmpeg
  // ignores SIGINT here: a Ctrl-C goes to the whole process group, and the run itself closes the
  // pipe so that ffmpeg finalises the frames so far.
  const std::string cmd = "exec ffmpeg -hide_banner -loglevel error -nostdin -y -f rawvideo -pix_fmt rgb24 -s " +
                          std::to_string(settings_.size.width) + "x" + std::to_string(settings_.size.height) +
                          " -r " + std::to_string(settings_.fps) + " -i - -an -c:v libx264 -preset ultrafast -crf " +
                          std::to_string(settings_.crf) + " -pix_fmt yuv420p " + shell_quote(temporary_);
  // Block SIGINT in the child only: popen forks a shell that execs ffmpeg.
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  pipe_ = ::popen(cmd.c_str(), "w");
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (pipe_ == nullptr) throw std::runtime_error("cannot start ffmpeg");
}

VideoSink::~VideoSink() {
  if (pipe_ != nullptr) {
    try {
      finish();
    } catch (const std::exception&) {
      // A destructor cannot report; finish() is the place to learn of a failure.
    }
  }
}

void VideoSink::write(const Frame& frame) {
  if (pipe_ == nullptr) throw std::runtime_error("video already finished");
  if (frame.width != settings_.size.width || frame.height != settings_.size.height)
    throw std::runtime_error("frame size differs from the video's");
  if (std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_) != frame.rgb.size())
    throw std::runtime_error("ffmpeg stopped taking frames for " + settings_.path);
  ++frames_;
}

void VideoSink::finish() {
  if (pipe_ == nullptr) return;
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0) {
    std::remove(temporary_.c_str());
    throw std::runtime_error("ffmpeg failed writing " + settings_.path);
  }
  if (std::rename(temporary_.c_str(), settings_.path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + temporary_ + " to " + settings_.path);
}

}  // namespace offroad::render
