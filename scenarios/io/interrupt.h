// Ctrl-C and SIGTERM end a run or a sweep early instead of killing the process: while an
// InterruptGuard lives, either signal sets its flag, which the step loop reads; the outputs so far
// are then written whole and the command exits with 128 + the signal's number (130, 143). The
// previous handlers come back when the guard goes, also when an exception passes.
#pragma once

#include <atomic>
#include <csignal>

namespace offroad::scenarios {

class InterruptGuard {
 public:
  InterruptGuard();  // one at a time
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  const std::atomic<bool>* flag() const;
  bool interrupted() const { return flag()->load(); }
  int exit_status() const;  // 128 + the signal that came (130 for SIGINT)

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

}  // namespace offroad::scenarios
