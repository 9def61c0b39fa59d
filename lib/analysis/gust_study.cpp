#include "asekit/analysis/gust_study.hpp"

#include <memory>

#include "asekit/analysis/gust_variants.hpp"
#include "asekit/analysis/study.hpp"
#include "asekit/core/error.hpp"

namespace ase {

std::vector<GustStudyOutcome> run_gust_study(const std::vector<GustPlant>& plants,
                                             const std::vector<GustStudyCase>& cases,
                                             const GustOptions& options, int threads,
                                             const std::function<void(int, int)>& progress) {
  std::vector<GustStudyOutcome> out(cases.size());
  // The von Karman fit is cached behind a mutex; compute it once before the workers start.
  for (const auto& c : cases)
    if (c.turbulence.kind == SpectrumKind::von_karman) {
      rational_shape(SpectrumKind::von_karman, options.von_karman_order);
      break;
    }
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (cases[i].plant < 0 || static_cast<std::size_t>(cases[i].plant) >= plants.size())
      throw InputError("study case " + std::to_string(i + 1) + ": plant index out of range");
  // A plant with several cases is decomposed once and its variants solved in its modal
  // coordinates (gust_variants.hpp); one case alone is cheaper on the single-case path.
  std::vector<int> count(plants.size(), 0);
  for (const auto& c : cases) ++count[static_cast<std::size_t>(c.plant)];
  std::vector<std::size_t> decompose;
  for (std::size_t p = 0; p < plants.size(); ++p)
    if (options.modal_variants && count[p] > 1 && plants[p].num_states() > 0)
      decompose.push_back(p);
  std::vector<std::unique_ptr<ModalGustPlant>> modal(plants.size());
  run_study_cases(
      decompose.size(),
      [&](std::size_t i) {
        const std::size_t p = decompose[i];
        auto m = std::make_unique<ModalGustPlant>(plants[p]);
        if (m->basis_condition() <= options.max_basis_condition) modal[p] = std::move(m);
      },
      threads);  // a plant whose decomposition fails takes the single-case path
  const auto errors = run_study_cases(
      cases.size(),
      [&](std::size_t i) {
        const auto& c = cases[i];
        const auto p = static_cast<std::size_t>(c.plant);
        if (modal[p]) {
          out[i].modal = true;
          out[i].result = modal[p]->response(c.turbulence, options);
        } else {
          out[i].result = gust_response(plants[p], c.turbulence, options);
        }
      },
      threads, progress);
  for (std::size_t i = 0; i < cases.size(); ++i) out[i].error = errors[i];
  return out;
}

}  // namespace ase
