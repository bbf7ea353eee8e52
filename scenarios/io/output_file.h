// Output files appear whole or not at all (render/output_file.h writes them); this is where the
// commands check their output paths before any work, and the one rule for names that become
// file or folder names.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace offroad::scenarios {

// Names that become a file or folder name (a scenario's output folder, a study's plot): letters,
// digits, '.', '_' and '-', not empty and not starting with '.' (so never "." or "..").
bool is_file_name(std::string_view name);
inline constexpr std::string_view kFileNameRule = "must be letters, digits, '.', '_' or '-', not starting with '.'";

// Throws InputError when `path` exists and is not a regular file (a folder, FIFO, symlink or
// device): a file in an output folder that is yet to be made.
void check_replaceable(const std::string& option, const std::string& path);

// Throws InputError when `path` cannot be an output file: its folder does not exist or is not
// writable, or `path` exists and is not a regular file (a folder, FIFO, symlink or device).
void check_writable(const std::string& option, const std::string& path);

// Throws InputError when `dir` cannot be an output folder: it exists and is not a folder (a
// symlink is refused too), or it is missing and its nearest existing parent is not a writable
// folder. Creates nothing.
void check_output_folder(const std::string& option, const std::string& dir);

// Creates a folder (and its missing parents) for a command's outputs. Unless keep() is called, the
// folders it made are removed again when it goes (a failed command), those that are still empty.
// Throws std::runtime_error when the folder cannot be made.
class OutputFolder {
 public:
  explicit OutputFolder(const std::string& dir);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  void keep() { made_.clear(); }

 private:
  std::vector<std::string> made_;  // innermost last
};

// Writes `content` to `path` whole or not at all. Throws std::runtime_error on an I/O failure.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace offroad::scenarios
