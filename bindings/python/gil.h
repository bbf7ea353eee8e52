// Long work (a run, a sweep) from Python: it runs on a thread of its own while the calling thread
// waits with the GIL released, so other Python threads go on, and Ctrl-C still reaches Python.
//
// CPython runs signal handlers only on the main thread, between bytecodes, and a C++ call that
// holds on for minutes would delay KeyboardInterrupt until it returns. So the caller waits in short
// slices and, between them, takes the GIL and runs the handlers (PyErr_CheckSignals). When one
// raises (KeyboardInterrupt), the work's interrupt flag is set: the run loop stops at its next step
// and puts its outputs in place as the command line does on Ctrl-C. The exception is raised once
// the work has ended, so nothing outlives the call. The work itself never touches Python.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace offroad::python {

template <class Work>
void run_interruptibly(std::atomic<bool>& interrupt, Work&& work) {
  namespace py = pybind11;
  constexpr auto kSlice = std::chrono::milliseconds(20);  // how late a Ctrl-C is noticed, at most
  std::mutex mutex;
  std::condition_variable ended;
  bool done = false;
  std::exception_ptr error;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(mutex);
    done = true;
    ended.notify_one();
  });
  PyObject *type = nullptr, *value = nullptr, *traceback = nullptr;  // a signal handler's exception
  {
    const py::gil_scoped_release release;
    std::unique_lock<std::mutex> lock(mutex);
    while (!ended.wait_for(lock, kSlice, [&] { return done; })) {
      if (type != nullptr) continue;  // interrupted: only wait for the work to stop
      lock.unlock();
      {
        const py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) PyErr_Fetch(&type, &value, &traceback);
      }
      if (type != nullptr) interrupt.store(true);
      lock.lock();
    }
  }
  worker.join();
  if (type != nullptr) {
    PyErr_Restore(type, value, traceback);
    throw py::error_already_set();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace offroad::python
