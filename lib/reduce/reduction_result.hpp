#pragma once
/// @file
/// What every reduction method returns, and the Petrov-Galerkin projection they share.

#include <complex>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "asekit/core/state_space.hpp"

namespace ase {

/// One mode of the original model as modal reduction saw it.
struct ModeSummary {
  std::complex<double> eigenvalue;  ///< lambda, 1/s (Im >= 0 member of a pair)
  double frequency_hz = 0.0;        ///< |lambda| / 2 pi
  double damping = 0.0;             ///< -Re(lambda) / |lambda|
  bool structural = true;           ///< false: aerodynamic / first-order state mode
  std::string dominant;             ///< dominant states, "name (48%); other (31%)"
  bool kept = false;
};

/// Outcome of a model reduction. The reduced model keeps the original inputs, disturbances,
/// outputs (names, units, frames) and operating point; only the states change.
struct ReductionResult {
  StateSpace model;    ///< reduced model
  std::string method;  ///< "balanced", "balanced-band", "spa", "modal", "residualize",
                       ///< "quasi-static", "balanced-common"
  /// Hankel singular values of the stable part, decreasing (balanced and spa; empty otherwise).
  Vector hsv;
  int num_unstable = 0;  ///< poles with Re(lambda) >= alpha kept exactly (leading states)
  double alpha = 0.0;    ///< stability boundary used, 1/s (balanced and spa)
  /// A-priori bound on ||G - Gr||_inf, 2 (sigma_{r+1} + ... + sigma_ns) for balanced truncation
  /// and SPA; NaN for methods without one (modal truncation, residualization).
  double bound = std::numeric_limits<double>::quiet_NaN();
  /// G - Gr as a model when the method knows it in closed form (modal truncation: the discarded
  /// modes Gd; modal residualization: Gd(s) - Gd(0)); inputs [u w], outputs y. Empty otherwise.
  std::optional<StateSpace> error_model;
  /// Modal methods: every mode of the original, in frequency order, with `kept` set.
  std::vector<ModeSummary> modes;
};

/// Petrov-Galerkin projection x = V z, z' = Wt A V z + Wt [B G] [u; w], y = C V z + ...
/// with Wt V = I (Wt is the left basis, k x n; V the right basis, n x k). The signals other
/// than states are those of `sys`. @throws DimensionError when the sizes do not fit;
/// NumericalError as with_signals_of.
StateSpace project(const StateSpace& sys, const Matrix& V, const Matrix& Wt, SignalList states);

/// Model with the given matrices and the inputs, disturbances, outputs and operating point of
/// `like` (Bw, Dw hold the inputs then the disturbances as columns). @throws NumericalError
/// "model reduction: the reduced model: A(i,j) is Inf ..." when a matrix is not finite.
StateSpace with_signals_of(const StateSpace& like, Matrix A, const Matrix& Bw, Matrix C,
                           const Matrix& Dw, SignalList states);

/// States named prefix1..prefixN, kind none, derivative order 1, with a description each.
SignalList numbered_states(const std::string& prefix, int n, const std::string& description);

}  // namespace ase
