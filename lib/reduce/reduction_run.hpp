#pragma once
/// @file
/// What `ase-reduce` does, as one library call: read one plant (or several with a common
/// basis), keep the named signals, reduce by the chosen method, write the reduced model(s),
/// measure the achieved error and return the report as result tables (docs/reduce.md "Tool").

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "asekit/core/result_table.hpp"

namespace ase {

struct ReductionRequest {
  std::vector<std::filesystem::path> plants;   ///< model files; several only with common_basis
  std::vector<std::filesystem::path> outputs;  ///< reduced model files, one per plant
  std::string method = "balanced";             ///< modal, residualize, balanced or spa
  bool common_basis = false;                   ///< balanced truncation in one state basis
  std::optional<int> order;                    ///< balanced/spa: states; modal: structural modes
  std::optional<double> tolerance;             ///< balanced/spa: keep HSV > tolerance
  std::optional<double> alpha;                 ///< stability boundary (<= 0, 1/s)
  std::string variant = "balancing-free";      ///< or square-root
  bool equilibrate = false;                    ///< scale (A,B,C) before balancing (TB01ID)
  std::vector<double> band_hz;                 ///< {F0, F1} or empty (modal: selection;
                                               ///< balanced: frequency-limited Gramians)
  std::optional<double> max_damping;           ///< modal: keep modes with damping <= this
  std::string modes;                           ///< modal: dominant-state patterns
  std::string aero = "keep";                   ///< modal: keep or discard aerodynamic modes
  std::string states;                          ///< residualize: state patterns
  std::string dofs;                            ///< residualize a second-order model: DOFs
  std::string inputs, outputs_kept, disturbances;  ///< signal patterns (empty: all)
  bool compute_error = true;                       ///< H-infinity error (AB13DD, O(n^3) per step)
  /// Frequency comparison sigma_max(G), sigma_max(Gr), sigma_max(G - Gr) on `frequency_points`
  /// log-spaced frequencies from frequency_range_hz[0] to [1]; none when false.
  bool frequency_response = false;
  std::vector<double> frequency_range_hz{0.01, 100.0};
  int frequency_points = 200;
  std::function<void(const std::string&)> progress;  ///< progress messages (may be empty)
};

struct ReductionRun {
  /// Tool "ase-reduce". Tables: `summary` (one row per plant: plant, model, output, method,
  /// original_order, order, num_unstable, alpha, band_low_hz, band_high_hz, bound,
  /// bound_guaranteed, error_hinf, error_peak_rad_s, error_message, reduced_max_real_part),
  /// `hsv` (balanced/spa: index, hsv, kept) and `modes` (modal methods: mode, kept, class,
  /// real, imag, freq_hz, damping, dominant_states). docs/reduce.md "Tool".
  ResultDocument document;
  /// With frequency_response: freq_hz, sigma_max_full, sigma_max_reduced, sigma_max_error (a
  /// leading `plant` column, 1-based, with common_basis).
  std::optional<ResultTable> frequency_table;
  std::vector<std::string> warnings;  ///< a reduced plant of a common basis that is not stable
};

/// Runs the reduction the request describes and writes each reduced model to its output file
/// (the format from the extension, io/model_file.hpp). Cost: the reduction (balanced O(n^3),
/// modal one eigen-decomposition) plus, with compute_error, AB13DD on the error system.
/// @throws InputError for an inconsistent request (options of another method, a plant count
/// that does not match the outputs, --dofs on a first-order model, ...) naming the options;
/// the readers', writers' and reductions' errors.
ReductionRun run_reduction(const ReductionRequest& request);

}  // namespace ase
