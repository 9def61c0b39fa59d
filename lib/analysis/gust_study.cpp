#include "analysis/gust_study.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "core/error.hpp"

namespace ase::gust {

std::vector<GustStudyOutcome> run_gust_study(const std::vector<GustPlant>& plants,
                                             const std::vector<GustStudyCase>& cases,
                                             const GustOptions& options, int threads,
                                             const std::function<void(int, int)>& progress) {
  std::vector<GustStudyOutcome> out(cases.size());
  if (cases.empty()) return out;
  // The von Karman fit is cached behind a mutex; compute it once before the workers start.
  for (const auto& c : cases)
    if (c.turbulence.kind == SpectrumKind::von_karman) {
      rational_shape(SpectrumKind::von_karman, options.von_karman_order);
      break;
    }
  int n = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  n = std::clamp(n, 1, static_cast<int>(cases.size()));
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < cases.size(); i = next++) {
      const auto& c = cases[i];
      try {
        if (c.plant < 0 || static_cast<std::size_t>(c.plant) >= plants.size())
          throw InputError("study case " + std::to_string(i + 1) + ": plant index out of range");
        out[i].result =
            gust_response(plants[static_cast<std::size_t>(c.plant)], c.turbulence, options);
      } catch (const std::exception& e) {
        out[i].error = e.what();
      }
      const int d = ++done;
      if (progress) {
        std::lock_guard lock(progress_mutex);
        progress(d, static_cast<int>(cases.size()));
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < n; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return out;
}

}  // namespace ase::gust
