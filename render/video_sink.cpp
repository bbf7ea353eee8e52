#include "render/video_sink.h"

#include "render/edge_filter.h"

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
  thread_ = std::thread([this] { feed(); });
}

void VideoSink::feed() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return has_waiting_ || closing_; });
    if (!has_waiting_) return;  // closing, nothing left
    std::swap(waiting_, encoding_);
    has_waiting_ = false;
    changed_.notify_all();
    lock.unlock();
    const Frame* out = &encoding_;
    if (settings_.smooth_edges) {
      smooth_edges(encoding_.rgb, encoding_.width, encoding_.height, luma_, filtered_);
      out = &filtered_;
    }
    const bool ok = std::fwrite(out->rgb.data(), 1, out->rgb.size(), pipe_) == out->rgb.size();
    lock.lock();
    if (!ok) {
      failed_ = true;
      changed_.notify_all();
      return;
    }
  }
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
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return !has_waiting_ || failed_; });
  if (failed_) throw std::runtime_error("ffmpeg stopped taking frames for " + settings_.path);
  waiting_.width = frame.width;
  waiting_.height = frame.height;
  waiting_.rgb.assign(frame.rgb.begin(), frame.rgb.end());  // reuses the buffer's capacity
  has_waiting_ = true;
  changed_.notify_all();
  ++frames_;
}

void VideoSink::finish() {
  if (pipe_ == nullptr) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  thread_.join();  // the waiting frame is written first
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
