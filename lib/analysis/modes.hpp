#pragma once
/// @file
/// Eigen-analysis of a linear model: eigenvalues, natural frequency, damping ratio and the states
/// that dominate each mode (participation factors). The shared mechanism for "dominant states"
/// of every analysis tool (ase-modes, ase-periodic, Campbell diagrams, root loci).

#include <complex>
#include <string>
#include <vector>

#include "asekit/core/result_table.hpp"
#include "asekit/core/state_space.hpp"

namespace ase {

/// One state's share in a mode.
struct StateShare {
  int state = 0;       ///< index into the model's states
  double share = 0.0;  ///< normalized participation factor, in [0, 1]
};

/// One mode: a real eigenvalue, or the member with positive imaginary part of a
/// complex-conjugate pair (its partner is implied).
struct Mode {
  std::complex<double> eigenvalue;  ///< lambda, 1/s
  /// Undamped natural frequency |lambda| / (2 pi), Hz (as MATLAB's damp() reports wn, in Hz).
  double frequency_hz = 0.0;
  /// Damped frequency |Im lambda| / (2 pi), Hz.
  double damped_frequency_hz = 0.0;
  /// Damping ratio zeta = -Re(lambda) / |lambda|: > 0 stable, < 0 unstable, 1 for a stable real
  /// mode, -1 for an unstable real mode; 0 by convention for lambda = 0 (neutral).
  double damping = 0.0;
  /// Participation of every state, p_k = |l_k r_k| / sum_j |l_j r_j| with r the right and l the
  /// left eigenvector (l^H A = lambda l^H); sums to 1 and does not depend on eigenvector scaling.
  Vector participation;
  /// States with the largest participation, descending (see ModalOptions).
  std::vector<StateShare> dominant;
  /// Right eigenvector r (A r = lambda r), unit 2-norm; empty unless ModalOptions::eigenvectors.
  ComplexVector right_vector;
};

/// Choices of modal_analysis().
struct ModalOptions {
  int max_dominant = 3;            ///< at most this many dominant states per mode
  double dominant_fraction = 0.1;  ///< ... each with at least this fraction of the largest share
  bool eigenvectors = false;       ///< keep Mode::right_vector
};

/// Outcome of modal_analysis(). `status` is not ok only when LAPACK's QR algorithm did not
/// converge; `message` then says so and `modes` is empty.
struct ModalResult {
  enum class Status { ok, no_convergence };
  Status status = Status::ok;
  std::string message;
  std::vector<Mode> modes;  ///< sorted by frequency_hz, then by damping, then by Re(lambda)
  bool ok() const { return status == Status::ok; }
};

/// Eigen-analysis of a square matrix A (nx x nx) by LAPACK dgeev (balancing, Hessenberg QR, left
/// and right eigenvectors); O(nx^3). Every eigenvalue appears once: real eigenvalues as they are,
/// complex pairs by the member with Im > 0. @throws DimensionError when A is not square.
ModalResult modal_analysis(const Matrix& A, const ModalOptions& options = {});

/// Eigen-analysis of the state matrix of a model (the input and output matrices play no part).
ModalResult modal_analysis(const StateSpace& sys, const ModalOptions& options = {});

/// The dominant states as text, "name (48%); other (31%)" (percent rounded to integers).
/// @throws DimensionError when a dominant index does not fit `states`.
std::string dominant_states_text(const Mode& mode, const SignalList& states);

/// The mode table of ase-modes (docs/tools.md "ase-modes"): table "modes" with the columns
/// mode (1-based), eigenvalue (text, "re+imi"), real, imag (1/s), freq_hz (|lambda|/2pi),
/// freq_damped_hz (|Im lambda|/2pi), damping (-Re/|lambda|) and dominant_states
/// (dominant_states_text). Cost O(modes x dominant). @throws DimensionError when a dominant
/// index does not fit `states`.
ResultTable mode_table(const ModalResult& result, const SignalList& states);

/// Eigen-analysis of a model as a result document: modal_analysis(sys, options) and its
/// mode_table, metadata model (`source`), states (count). Cost: one dgeev, O(n^3).
/// @throws NumericalError naming `source` when the eigen-analysis fails.
ResultDocument modes_document(const StateSpace& sys, const std::string& source,
                              const ModalOptions& options = {});

}  // namespace ase
