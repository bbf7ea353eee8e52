#include "scenarios/output_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "scenarios/yaml_reader.h"

namespace offroad::scenarios {

namespace fs = std::filesystem;

void check_writable(const std::string& option, const std::string& path) {
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError("offroad: error: " + option + " = '" + path + "': folder '" + dir.string() + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError("offroad: error: " + option + " = '" + path + "': folder '" + dir.string() + "' is not writable");
  if (fs::is_directory(path, ec))
    throw InputError("offroad: error: " + option + " = '" + path + "': is a folder, expected a file name");
}

std::string temporary_beside(const std::string& path) { return path + ".tmp-" + std::to_string(::getpid()); }

void commit_file(const std::string& temporary, const std::string& path) {
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw std::runtime_error("cannot rename " + temporary + " to " + path);
  }
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = temporary_beside(path);
  {
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write " + path);
    }
  }
  commit_file(tmp, path);
}

}  // namespace offroad::scenarios
