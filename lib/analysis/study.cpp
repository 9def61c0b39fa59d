#include "asekit/analysis/study.hpp"

#include <algorithm>

#include "asekit/linalg/blas_threads.hpp"
#include <atomic>
#include <mutex>

#include "asekit/core/cancellation.hpp"
#include "asekit/linalg/parallel_for.hpp"

namespace ase {

std::vector<std::string> run_study_cases(std::size_t count,
                                         const std::function<void(std::size_t)>& run_case,
                                         int threads,
                                         const std::function<void(int, int)>& progress) {
  std::vector<std::string> errors(count);
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  parallel_for(count, threads, [&](std::size_t i) {
    try {
      run_case(i);
    } catch (const Cancelled&) {
      throw;  // the caller stops the study (core/cancellation.hpp), not a failed case
    } catch (const std::exception& e) {
      errors[i] = e.what();
      if (errors[i].empty()) errors[i] = "unknown error";
    }
    const int d = ++done;
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(d, static_cast<int>(count));
    }
  });
  return errors;
}

}  // namespace ase
