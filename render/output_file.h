// Output files appear whole or not at all. A file is written under a temporary name beside its
// target, every write checked; it is renamed over the target only after a checked flush, sync and
// close, and only when the target is absent or a regular file (never over a FIFO, a symlink or a
// device). A temporary that is not committed is removed when its owner goes away.
// render/ is the lowest layer that writes files (frames, videos); the layers above use these too.
#pragma once

#include <string>
#include <string_view>

namespace offroad::render {

// Why `path` may not be written to: "" when it is absent or a regular file, else e.g.
// "exists and is not a regular file (a FIFO)". The path itself is not followed (a symlink is refused).
std::string output_file_refusal(const std::string& path);
// The same for a folder: "" when it is absent or a directory (not a symlink to one).
std::string output_folder_refusal(const std::string& path);

class TemporaryFile {
 public:
  // Creates a new, empty temporary beside `target` ("out.csv" -> "out.csv.tmp-<pid>-<n><suffix>"),
  // never following or reusing an existing entry. Throws std::runtime_error.
  explicit TemporaryFile(std::string target, std::string_view suffix = "");
  ~TemporaryFile();  // removes the temporary unless committed
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  // Appends `text` (buffered). Throws std::runtime_error naming the target on a failed write.
  void write(std::string_view text);
  // Closes this process's handle so that another program (gnuplot, ffmpeg) writes the file by name.
  void close_for_child();
  // Flushes, syncs and closes, each checked, then renames over the target. Throws
  // std::runtime_error (and the temporary is removed) on any failure.
  void commit();

  const std::string& path() const { return temporary_; }
  const std::string& target() const { return target_; }

 private:
  void flush_buffer();
  [[noreturn]] void fail(const std::string& what, int error);

  std::string target_, temporary_;
  std::string buffer_;
  int fd_ = -1;
  bool committed_ = false;
};

// Writes `content` to `path` whole or not at all. Throws std::runtime_error.
void write_file_whole(const std::string& path, std::string_view content);

}  // namespace offroad::render
