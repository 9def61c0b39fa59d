#pragma once
/// @file
/// The parallel loop of asekit: independent cases (sweep points, study cases, fan-plot speeds,
/// Jacobian columns) shared out over the machine's cores, BLAS held at one thread meanwhile.
///
/// Case-level parallelism is the better split for these loops (blas_threads.hpp says why: a
/// multi-threaded OpenBLAS inside every worker oversubscribes the cores), so while more than one
/// worker runs, a SingleThreadedBlas guard is alive. Workers take the next case index from a
/// shared counter, so uneven cases balance themselves; each case must write only its own result
/// slot, which makes the result independent of the number of threads.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "asekit/linalg/blas_threads.hpp"

namespace ase {

/// The thread count a `threads` option means: itself when > 0, otherwise (0, the default) every
/// core, std::thread::hardware_concurrency() (at least 1).
inline int thread_count(int requested) {
  return requested > 0 ? requested
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

/// Runs job(i) for i = 0 .. count-1 on min(thread_count(threads), count) threads, the calling
/// thread being one of them; with more than one worker BLAS runs single-threaded meanwhile. When a
/// job throws, no further case is started and the first exception is rethrown once every worker has
/// stopped (a job that wants to record failures and go on catches them itself).
/// `job` must be callable concurrently from several threads.
template <class Job>
void parallel_for(std::size_t count, int threads, const Job& job) {
  if (count == 0) return;
  const int used =
      static_cast<int>(std::min(static_cast<std::size_t>(thread_count(threads)), count));
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        job(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = count;
        return;
      }
    }
  };
  std::optional<SingleThreadedBlas> one_blas_thread;
  if (used > 1) one_blas_thread.emplace();
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(used - 1));
  try {
    for (int t = 1; t < used; ++t) pool.emplace_back(work);
  } catch (...) {  // no more threads to be had: the ones started (and this one) do the work
  }
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace ase
