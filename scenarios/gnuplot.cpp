#include "scenarios/gnuplot.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "scenarios/output_file.h"
#include "scenarios/yaml_reader.h"

extern char** environ;

namespace offroad::scenarios {

namespace {

// Runs gnuplot with `args` (no shell: the arguments go to exec as they are), its standard input
// fed `input` through a pipe and its standard output and error into `log_path`. Returns the exit
// status from waitpid, or -1 when gnuplot could not be started.
int spawn_gnuplot(const std::vector<std::string>& args, const std::string& input, const std::string& log_path) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (spawned != 0) {
    ::close(fds[1]);
    return -1;
  }
  // A gnuplot that stops reading early must not kill us with SIGPIPE: block it in this thread
  // while writing, and take back a SIGPIPE the writes raised (EPIPE is then the report).
  sigset_t pipe_only, previous;
  sigemptyset(&pipe_only);
  sigaddset(&pipe_only, SIGPIPE);
  sigset_t pending;
  sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE) == 1;
  pthread_sigmask(SIG_BLOCK, &pipe_only, &previous);
  std::size_t written = 0;
  bool broken = false;
  while (written < input.size()) {
    const ssize_t n = ::write(fds[1], input.data() + written, input.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      broken = true;
      break;
    }
    written += static_cast<std::size_t>(n);
  }
  ::close(fds[1]);
  if (broken && !was_pending) {
    const timespec no_wait{0, 0};
    while (sigtimedwait(&pipe_only, nullptr, &no_wait) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

}  // namespace

void require_gnuplot(const std::string& option) {
  if (spawn_gnuplot({"gnuplot", "--version"}, "", "/dev/null") != 0)
    throw InputError("offroad: error: " + option + ": gnuplot is not installed (Debian package gnuplot-nox)");
}

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string gnuplot_text(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    if (c == '_' || c == '^' || c == '@' || c == '&' || c == '~' || c == '{' || c == '}') escaped += '\\';
    escaped += c;
  }
  return gnuplot_quote(escaped);
}

void run_gnuplot(const std::string& script, const std::string& png_path) {
  const std::string tmp = temporary_beside(png_path);
  std::string body = script;
  for (std::size_t pos; (pos = body.find("@OUTPUT@")) != std::string::npos;) body.replace(pos, 8, gnuplot_quote(tmp));
  // gnuplot's messages are kept aside and shown only if it fails: its warnings about a flat
  // curve (a quantity that stays zero in a run) are no news to the user.
  const std::string log = tmp + ".log";
  const int status = spawn_gnuplot({"gnuplot"}, body, log);
  if (status == -1) throw std::runtime_error("cannot start gnuplot");
  std::error_code ec;
  if (status != 0 || !std::filesystem::exists(tmp)) {
    std::ifstream in(log);
    std::string first_line;
    std::getline(in, first_line);
    std::filesystem::remove(tmp, ec);
    std::filesystem::remove(log, ec);
    throw std::runtime_error("gnuplot failed drawing " + png_path + (first_line.empty() ? "" : ": " + first_line));
  }
  std::filesystem::remove(log, ec);
  commit_file(tmp, png_path);
}

}  // namespace offroad::scenarios
