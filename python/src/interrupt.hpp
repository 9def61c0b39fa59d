#pragma once
// Ctrl-C for the long library calls of the Python module. The call runs on a worker thread
// while the calling Python thread, GIL released, polls PyErr_CheckSignals every 50 ms; on a
// SIGINT the flag is set, the library's progress hooks (any thread) throw ase::Cancelled
// (core/cancellation.hpp), the computation stops at its next case boundary, and the call raises
// the KeyboardInterrupt once the worker has finished. Nothing is written after a cancellation
// (the library writes its files only after the computation).

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "asekit/core/cancellation.hpp"

namespace asepy {

/// What the progress hooks check.
class Interrupt {
 public:
  /// @throws ase::Cancelled after Ctrl-C. Callable from any thread.
  void check() const {
    if (stop_.load(std::memory_order_relaxed)) throw ase::Cancelled("interrupted (Ctrl-C)");
  }
  void request() { stop_ = true; }

 private:
  std::atomic<bool> stop_{false};
};

/// Runs fn(interrupt) (which must not touch Python objects) with the GIL released and returns
/// its result; raises KeyboardInterrupt (or whatever the Python signal handler raised) after
/// Ctrl-C, else rethrows fn's exception.
template <class F>
auto run_interruptible(F&& fn) {
  namespace py = pybind11;
  using R = decltype(fn(std::declval<const Interrupt&>()));
  Interrupt flag;
  std::optional<R> result;
  std::exception_ptr error;
  std::mutex m;
  std::condition_variable cv;
  bool done = false, interrupted = false;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result.emplace(fn(static_cast<const Interrupt&>(flag)));
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(m);
      done = true;
      cv.notify_one();
    });
    std::unique_lock<std::mutex> lock(m);
    while (!cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
      if (interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        interrupted = PyErr_CheckSignals() != 0;  // the exception stays set until raised below
      }
      if (interrupted) flag.request();
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

}  // namespace asepy
