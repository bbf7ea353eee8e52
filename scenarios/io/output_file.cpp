#include "scenarios/io/output_file.h"

#include <unistd.h>

#include <filesystem>

#include "render/output_file.h"
#include "scenarios/io/yaml_reader.h"

namespace offroad::scenarios {

namespace fs = std::filesystem;

bool is_file_name(std::string_view name) {
  return !name.empty() && name.front() != '.' &&
         name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") ==
             std::string_view::npos;
}

void check_replaceable(const std::string& option, const std::string& path) {
  const std::string refusal = render::output_file_refusal(path);
  if (!refusal.empty()) throw InputError("offroad", option, path, refusal);
}

void check_writable(const std::string& option, const std::string& path) {
  check_replaceable(option, path);
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError("offroad", option, path, "folder '" + dir.string() + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError("offroad", option, path, "folder '" + dir.string() + "' is not writable");
}

void check_output_folder(const std::string& option, const std::string& dir) {
  const std::string refusal = render::output_folder_refusal(dir);
  if (!refusal.empty()) throw InputError("offroad", option, dir, refusal);
  fs::path existing = fs::absolute(dir).lexically_normal();
  std::error_code ec;
  while (!fs::exists(fs::symlink_status(existing, ec)) && existing.has_relative_path()) existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    throw InputError("offroad", option, dir, "'" + existing.string() + "' is not a folder");
  if (::access(existing.c_str(), W_OK) != 0)
    throw InputError("offroad", option, dir, "folder '" + existing.string() + "' is not writable");
}

OutputFolder::OutputFolder(const std::string& dir) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = fs::absolute(dir).lexically_normal(); !fs::exists(fs::symlink_status(p, ec)) && p.has_relative_path();
       p = p.parent_path())
    if (!p.filename().empty()) missing.push_back(p);
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (!fs::create_directory(*it, ec) && ec) {
      for (auto made = made_.rbegin(); made != made_.rend(); ++made) fs::remove(*made, ec);
      throw std::runtime_error("cannot make the folder " + it->string() + ": " + ec.message());
    }
    made_.push_back(it->string());
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  for (auto it = made_.rbegin(); it != made_.rend(); ++it) fs::remove(*it, ec);  // only removes an empty folder
}

void write_file_atomically(const std::string& path, const std::string& content) { render::write_file_whole(path, content); }

}  // namespace offroad::scenarios
