// A helper program (ffmpeg, gnuplot) run with an argument vector: no shell ever sees the arguments,
// so no user text (a path, a scenario name) can run a command. Its standard input is a pipe the
// caller feeds; a child that stops reading is reported as a failed write, never as SIGPIPE.
#pragma once

#include <string>
#include <vector>

namespace offroad::render {

struct ChildOptions {
  // Where the child's standard output and error go: "" inherits ours.
  std::string output_path;
  // Signals blocked in the child: SIGINT and SIGTERM for an encoder that the run itself ends by
  // closing its input (a Ctrl-C goes to the whole process group).
  bool ignore_interrupts = false;
};

class ChildProcess {
 public:
  // Starts args[0] (found on PATH) with `args`. Throws std::runtime_error when it cannot be started.
  ChildProcess(const std::vector<std::string>& args, const ChildOptions& options);
  ~ChildProcess();  // closes the input and waits for the child
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Writes all of `data` to the child's standard input; false when the child no longer reads it.
  bool write_input(const void* data, std::size_t size);
  // Closes the input and waits: true when the child exited with status 0.
  bool finish();

 private:
  int input_ = -1;
  int pid_ = -1;
  int status_ = -1;
};

// True when `args` runs and exits with status 0 (its output discarded): is the program installed?
bool program_runs(const std::vector<std::string>& args);

}  // namespace offroad::render
