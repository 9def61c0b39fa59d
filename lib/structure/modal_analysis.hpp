#pragma once
/// @file
/// Natural modes of a structural model M q'' + G q' + K q = 0.
///
/// Without gyroscopic coupling (or when asked to ignore it) the modes solve the symmetric
/// generalized problem K x = omega^2 M x: dense LAPACK (dsygvd) below a size threshold,
/// shift-invert Lanczos (Spectra SymGEigsShiftSolver) on a CHOLMOD factorization of K - sigma M
/// above it. With G != 0 the quadratic problem (lambda^2 M + lambda G + K) x = 0 is solved as a
/// first-order companion problem (LAPACK dgeev): on the full model when dense, otherwise in the
/// space of the lowest symmetric modes (projected G), which is exact for the retained modes'
/// subspace and standard practice for rotor modes.

#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "asekit/structure/beam_assembly.hpp"

namespace ase {

enum class EigenMethod { automatic, dense, sparse };

/// How to compute modes.
struct ModeOptions {
  int count = 10;                 ///< number of lowest modes wanted (>= 1)
  EigenMethod method = EigenMethod::automatic;
  int sparse_threshold = 2000;    ///< automatic: sparse when the model has more DOFs
  bool gyroscopic = true;         ///< solve the quadratic problem when G != 0
  double type_threshold = 0.8;    ///< kinetic-energy fraction that names a mode's type
  /// Extra symmetric modes used as the basis of the projected quadratic problem (sparse path).
  int basis_extra = 20;
};

/// One mode. Frequencies in rad/s; eigenvalue lambda = -damping*frequency + i frequency sqrt(1-d^2).
struct BeamMode {
  double frequency = 0;           ///< |lambda| (rad/s); undamped natural frequency
  double damping = 0;             ///< -Re(lambda)/|lambda|; -1 for a static divergence
  std::complex<double> eigenvalue;
  std::string type;               ///< flap, lag, torsion, axial, coupled, rigid (or "-")
  /// Fractions of kinetic energy in (axial, lag, flap, torsion) DOFs; sum 1.
  std::array<double, 4> participation{0, 0, 0, 0};
  ComplexVector shape;            ///< DOF vector (complex for gyroscopic modes)
};

struct BeamModalResult {
  std::vector<BeamMode> modes;        ///< ascending frequency
  std::string method;             ///< "dense-lapack", "sparse-lanczos-cholmod", "+quadratic"
  std::vector<std::string> warnings;  ///< e.g. rigid-body modes of a free model
};

/// Modes of general matrices. `kinds` (one per DOF, may be empty) gives participation and
/// type; G may be empty (no gyroscopic term). Throws NumericalError when the factorization or
/// the iteration fails or a mode's eigenvalue or shape is not finite (a nearly singular M),
/// InputError on bad sizes or count.
BeamModalResult compute_modes(const SparseMatrix& M, const SparseMatrix& G, const SparseMatrix& K,
                          const std::vector<DofKind>& kinds, const ModeOptions& options);

/// Modes of an assembled beam at rotor speed omega (rad/s). Adds a warning naming the beam
/// when rigid-body (zero-frequency) modes appear; a NumericalError names the beam too.
BeamModalResult compute_modes(const BeamMatrices& beam, double omega, const ModeOptions& options);

}  // namespace ase
