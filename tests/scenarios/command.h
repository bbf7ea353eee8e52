// Runs the offroad binary in a test and captures what it says.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace offroad::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh, empty folder for one test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("offroad-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// `args` is appended to the binary's path as shell words.
inline CommandResult run_offroad(const std::string& args, const std::filesystem::path& dir) {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = std::string(OFFROAD_BINARY) + " " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

// `text` as one word for the shell that run_offroad and run_shell use.
inline std::string shell_word(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs `command` with bash; the exit status (-1 when killed by a signal).
inline int run_shell(const std::string& command) {
  const int status = std::system(("bash -c " + shell_word(command)).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Every entry under `dir` (relative paths; symlinks not followed), except run_offroad's own
// stdout.txt and stderr.txt: what a command left behind.
inline std::set<std::string> entries_under(const std::filesystem::path& dir) {
  std::set<std::string> found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string rel = std::filesystem::relative(e.path(), dir).string();
    if (rel != "stdout.txt" && rel != "stderr.txt") found.insert(rel);
  }
  return found;
}

inline void write_text(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

// A shipped scenario file by name ("lane_change" -> <source>/scenarios/lane_change.yaml).
inline std::string shipped_scenario(const std::string& name) {
  return std::string(OFFROAD_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

// A study file of the shipped stall_in_turn scenario in a fresh folder; `body` follows the kind,
// name and scenario lines.
inline std::string study_file(const std::string& test, const std::string& body) {
  const std::filesystem::path file = scratch_dir(test) / "study.yaml";
  write_text(file, "kind: study\nname: t\nscenario: " + shipped_scenario("stall_in_turn") + "\n" + body);
  return file.string();
}

}  // namespace offroad::testing
