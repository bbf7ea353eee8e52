#include "render/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>
#include <stdexcept>

extern char** environ;

namespace offroad::render {

namespace {

// posix_spawn's attribute and file-action objects, released whatever happens.
struct SpawnSetup {
  posix_spawnattr_t attr;
  posix_spawn_file_actions_t actions;
  SpawnSetup() {
    posix_spawnattr_init(&attr);
    posix_spawn_file_actions_init(&actions);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& args, const ChildOptions& options) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot start " + args.front() + ": no pipe");
  SpawnSetup setup;
  posix_spawn_file_actions_adddup2(&setup.actions, fds[0], STDIN_FILENO);
  if (!options.output_path.empty()) {
    posix_spawn_file_actions_addopen(&setup.actions, STDOUT_FILENO, options.output_path.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&setup.actions, STDOUT_FILENO, STDERR_FILENO);
  }
  // The child starts with SIGPIPE at its default whatever this process does with it, and with
  // the interrupts blocked when asked.
  sigset_t defaults, mask;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&setup.attr, &defaults);
  pthread_sigmask(SIG_SETMASK, nullptr, &mask);
  sigdelset(&mask, SIGPIPE);
  if (options.ignore_interrupts) {
    sigaddset(&mask, SIGINT);
    sigaddset(&mask, SIGTERM);
  }
  posix_spawnattr_setsigmask(&setup.attr, &mask);
  posix_spawnattr_setflags(&setup.attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawnp(&pid, args.front().c_str(), &setup.actions, &setup.attr, argv.data(), environ);
  ::close(fds[0]);
  if (spawned != 0) {
    ::close(fds[1]);
    throw std::runtime_error("cannot start " + args.front());
  }
  pid_ = pid;
  input_ = fds[1];
}

ChildProcess::~ChildProcess() { finish(); }

bool ChildProcess::write_input(const void* data, std::size_t size) {
  if (input_ < 0) return false;
  // A child that stops reading must not kill us with SIGPIPE: block it in this thread while
  // writing, and take back a SIGPIPE the write raised (EPIPE is then the report).
  sigset_t pipe_only, previous, pending;
  sigemptyset(&pipe_only);
  sigaddset(&pipe_only, SIGPIPE);
  sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE) == 1;
  pthread_sigmask(SIG_BLOCK, &pipe_only, &previous);
  const char* bytes = static_cast<const char*>(data);
  std::size_t written = 0;
  bool broken = false;
  while (written < size) {
    const ssize_t n = ::write(input_, bytes + written, size - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      broken = true;
      break;
    }
    written += static_cast<std::size_t>(n);
  }
  if (broken && !was_pending) {
    const timespec no_wait{0, 0};
    while (sigtimedwait(&pipe_only, nullptr, &no_wait) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return !broken;
}

bool ChildProcess::finish() {
  if (input_ >= 0) {
    ::close(input_);
    input_ = -1;
  }
  if (pid_ > 0) {
    int status = 0;
    pid_t r;
    while ((r = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
    }
    status_ = r == pid_ ? status : -1;
    pid_ = -1;
  }
  return status_ == 0;
}

bool program_runs(const std::vector<std::string>& args) {
  try {
    ChildProcess child(args, ChildOptions{"/dev/null", false});
    return child.finish();
  } catch (const std::runtime_error&) {
    return false;
  }
}

}  // namespace offroad::render
