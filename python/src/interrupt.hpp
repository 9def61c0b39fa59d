#pragma once
// Ctrl-C and progress for the long library calls of the Python module. The call runs on a
// worker thread while the calling Python thread, GIL released, polls PyErr_CheckSignals every
// 50 ms; on a SIGINT the flag is set, the library's progress hooks (any thread) throw
// ase::Cancelled (core/cancellation.hpp), the computation stops at its next case boundary, and
// the call raises the KeyboardInterrupt once the worker has finished. Nothing is written after a
// cancellation (the library writes its files only after the computation). The hooks also count
// the work done; the polling thread shows it on sys.stderr ("\rasekit: WHAT 12/40") when
// progress is on (asekit.set_progress; by default when sys.stderr is a terminal).

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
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
  /// check(), and `done` of `total` steps finished (total 0: a count without an end).
  void step(long long done, long long total) const {
    done_.store(done, std::memory_order_relaxed);
    total_.store(total, std::memory_order_relaxed);
    check();
  }
  void request() { stop_ = true; }
  long long done() const { return done_.load(std::memory_order_relaxed); }
  long long total() const { return total_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> stop_{false};
  mutable std::atomic<long long> done_{-1}, total_{0};
};

/// Whether the polling thread shows progress (asekit.set_progress: 1 on, 0 off, -1 when
/// sys.stderr is a terminal).
inline std::atomic<int>& progress_mode() {
  static std::atomic<int> mode{-1};
  return mode;
}

namespace detail {

// Shows the count on sys.stderr (GIL held); returns the count shown.
inline long long show_progress(const char* what, const Interrupt& flag, long long shown, bool& on) {
  namespace py = pybind11;
  const long long done = flag.done();
  if (done == shown || done < 0) return shown;
  if (progress_mode() < 0 && shown == -1) {
    try {
      on = py::module_::import("sys").attr("stderr").attr("isatty")().cast<bool>();
    } catch (const py::error_already_set&) {
      on = false;
    }
  }
  if (!on) return done;
  const long long total = flag.total();
  std::string text = std::string("\rasekit: ") + what + " " + std::to_string(done);
  if (total > 0) text += "/" + std::to_string(total);
  try {
    auto err = py::module_::import("sys").attr("stderr");
    err.attr("write")(text);
    err.attr("flush")();
  } catch (const py::error_already_set&) {
    on = false;
  }
  return done;
}

}  // namespace detail

/// Runs fn(interrupt) (which must not touch Python objects) with the GIL released and returns
/// its result; raises KeyboardInterrupt (or whatever the Python signal handler raised) after
/// Ctrl-C, else rethrows fn's exception. `what` names the steps in the progress line.
template <class F>
auto run_interruptible(const char* what, F&& fn) {
  namespace py = pybind11;
  using R = decltype(fn(std::declval<const Interrupt&>()));
  Interrupt flag;
  std::optional<R> result;
  std::exception_ptr error;
  std::mutex m;
  std::condition_variable cv;
  bool done = false, interrupted = false;
  bool show = progress_mode() > 0;
  long long shown = -1;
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
        if (!interrupted && progress_mode() != 0)
          shown = detail::show_progress(what, flag, shown, show);
      }
      if (interrupted) flag.request();
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  auto end_line = [&] {  // ends the progress line (no Python error set)
    if (!show || shown < 0) return;
    try {
      py::module_::import("sys").attr("stderr").attr("write")("\n");
    } catch (const py::error_already_set&) {
    }
  };
  if (interrupted) {
    py::error_already_set e;  // takes the KeyboardInterrupt out of the interpreter
    end_line();
    throw e;
  }
  end_line();
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

}  // namespace asepy
