#pragma once
/// @file
/// Scripted gust studies: many (plant, turbulence) cases run in parallel on the machine's
/// cores through the shared study engine (analysis/study.hpp, also used by ase-rlocus --study).
/// The study file format (YAML) is read by the ase-gust tool (docs/gust.md).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "asekit/analysis/gust_rms.hpp"

namespace ase {

struct GustStudyCase {
  int plant = 0;  ///< index into the plant list
  Turbulence turbulence;
};

struct GustStudyOutcome {
  std::optional<GustResult> result;
  std::string error;  ///< message of the InputError/NumericalError when the case failed
  /// Solved in the modal coordinates of its plant (gust_variants.hpp), not on its own.
  bool modal = false;
};

/// Runs every case with `threads` workers (0: std::thread::hardware_concurrency()). With
/// options.modal_variants (the default), every plant with more than one case is decomposed once
/// and its cases solved in its modal coordinates (ModalGustPlant: O(n (n_O^2 + n_f^2)) per case
/// after one O(n^3) decomposition); a plant whose eigenvector basis is worse than
/// options.max_basis_condition, or whose decomposition fails, and plants with a single case take
/// the single-case path (gust_response()).
/// `progress(done, total)` is called from the worker threads under a lock (may be empty).
/// A case that throws ase::Error records its message and the others go on.
std::vector<GustStudyOutcome> run_gust_study(const std::vector<GustPlant>& plants,
                                             const std::vector<GustStudyCase>& cases,
                                             const GustOptions& options, int threads = 0,
                                             const std::function<void(int, int)>& progress = {});

}  // namespace ase
