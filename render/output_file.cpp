#include "render/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace offroad::render {

namespace {

// What a non-regular entry is, for the message.
std::string kind_of(mode_t mode) {
  if (S_ISLNK(mode)) return "a symlink";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISREG(mode)) return "a file";
  return "something else";
}

// Buffered text is written out in pieces of about this size: few system calls, little memory.
constexpr std::size_t kBufferBytes = 1 << 16;

std::atomic<unsigned> g_temporary_count{0};

}  // namespace

std::string output_file_refusal(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode)) return "";
  return "exists and is not a regular file (" + kind_of(st.st_mode) + ")";
}

std::string output_folder_refusal(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || S_ISDIR(st.st_mode)) return "";
  return "exists and is not a folder (" + kind_of(st.st_mode) + ")";
}

TemporaryFile::TemporaryFile(std::string target, std::string_view suffix) : target_(std::move(target)) {
  // O_EXCL | O_NOFOLLOW: a name someone else put there (a symlink, a stale file) is never written through.
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    temporary_ = target_ + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(g_temporary_count++) +
                 std::string(suffix);
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno != EEXIST) break;
  }
  if (fd_ < 0) throw std::runtime_error("cannot write " + target_ + ": " + std::strerror(errno));
}

TemporaryFile::~TemporaryFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(temporary_.c_str());
}

void TemporaryFile::fail(const std::string& what, int error) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(temporary_.c_str());
  committed_ = true;  // nothing left to remove
  throw std::runtime_error(what + " " + target_ + ": " + std::strerror(error));
}

void TemporaryFile::flush_buffer() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("cannot write", n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void TemporaryFile::write(std::string_view text) {
  if (fd_ < 0) throw std::runtime_error("cannot write " + target_ + ": the file is closed");
  buffer_.append(text);
  if (buffer_.size() >= kBufferBytes) flush_buffer();
}

void TemporaryFile::close_for_child() {
  if (fd_ < 0) return;
  flush_buffer();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("cannot write", errno);
}

void TemporaryFile::commit() {
  if (committed_) throw std::runtime_error("cannot write " + target_ + ": already committed");
  if (fd_ < 0) {
    // Written by another program: open it again to sync what it wrote.
    fd_ = ::open(temporary_.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd_ < 0) fail("cannot write", errno);
  } else {
    flush_buffer();
  }
  if (::fsync(fd_) != 0) fail("cannot write", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("cannot write", errno);
  // Checked again here, just before the rename: the target may have changed since the run began.
  const std::string refusal = output_file_refusal(target_);
  if (!refusal.empty()) {
    ::unlink(temporary_.c_str());
    committed_ = true;
    throw std::runtime_error("cannot write " + target_ + ": " + refusal);
  }
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) fail("cannot rename a temporary to", errno);
  committed_ = true;
}

void write_file_whole(const std::string& path, std::string_view content) {
  TemporaryFile file(path);
  file.write(content);
  file.commit();
}

}  // namespace offroad::render
