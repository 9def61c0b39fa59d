#pragma once
/// @file
/// Thin wrappers of the SLICOT balancing model-reduction routines (continuous time):
///
/// | routine | method | model |
/// |---------|--------|-------|
/// | AB09AD  | balanced truncation (B&T)                  | stable (A,B,C) |
/// | AB09BD  | singular perturbation approximation (SPA)  | stable (A,B,C,D) |
/// | AB09MD  | B&T of the ALPHA-stable part, rest kept     | any (A,B,C) |
/// | AB09ND  | SPA of the ALPHA-stable part, rest kept     | any (A,B,C,D) |
///
/// plus TB01KD, the additive stable/antistable split the last two use. Every routine gives the
/// Hankel singular values sigma_1 >= ... >= sigma_ns of the (ALPHA-stable part of the) model and
/// guarantees  sigma_{r+1} <= ||G - Gr||_inf <= 2 (sigma_{r+1} + ... + sigma_ns).
/// Matrices are passed column-major with leading dimension = rows (Eigen's layout).
/// Nothing is thrown for numerical failures: the Status carries INFO/IWARN and their meaning.

#include "asekit/core/state_space.hpp"
#include "asekit/linalg/slicot_status.hpp"

namespace ase {

/// JOB of AB09xD: square-root balancing ('B': the reduced model is balanced) or the
/// balancing-free square-root variant ('N': better conditioned projection, model not balanced).
enum class Balancing { square_root, balancing_free };

/// What the caller asks of an AB09xD routine.
struct Ab09Request {
  Balancing balancing = Balancing::balancing_free;
  bool equilibrate = false;  ///< EQUIL = 'S': scale (A,B,C) with TB01ID first
  bool fixed_order = true;   ///< ORDSEL: 'F' (use `order`) or 'A' (order from `tol1`)
  int order = 0;             ///< NR on entry when fixed_order
  double tol1 = 0.0;  ///< TOL / TOL1: HSV threshold when !fixed_order (<= 0: minimal realization)
  double tol2 = 0.0;  ///< TOL2 (AB09BD/ND): minimal-realization threshold (<= 0: default)
  /// ALPHA (AB09MD/ND): eigenvalues with Re(lambda) < alpha form the stable part (alpha <= 0);
  /// the others are kept exactly. SLICOT replaces 0 by -sqrt(eps).
  double alpha = 0.0;
};

/// Reduced model and Hankel singular values.
struct Ab09Result {
  Matrix A, B, C, D;       ///< reduced model (D = input D for B&T, SPA changes it)
  Vector hsv;              ///< HSV of the (ALPHA-stable part of the) model, decreasing; size ns
  int order = 0;           ///< NR on exit
  int num_unstable = 0;    ///< NU: leading block of A kept exactly (AB09MD/ND; 0 otherwise)
  int minimal_order = -1;  ///< IWORK(1) on exit when the routine reports it (AB09BD/ND), else -1
  Status status;
};

/// AB09AD: balanced truncation of a stable model. INFO = 2 when A is not stable.
Ab09Result ab09ad(const Matrix& A, const Matrix& B, const Matrix& C, const Ab09Request& req);
/// AB09BD: singular perturbation approximation of a stable model (D is changed).
Ab09Result ab09bd(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                  const Ab09Request& req);
/// AB09MD: balanced truncation of the ALPHA-stable part; the unstable part is kept exactly.
Ab09Result ab09md(const Matrix& A, const Matrix& B, const Matrix& C, const Ab09Request& req);
/// AB09ND: SPA of the ALPHA-stable part; the unstable part is kept exactly.
Ab09Result ab09nd(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                  const Ab09Request& req);

/// TB01KD: A <- U^-1 A U block diagonal, leading `num_in_domain` block with Re(lambda) > alpha
/// (unstable domain first, as AB09MD/ND order it), B <- U^-1 B, C <- C U. Both diagonal
/// blocks are in standardized real Schur form; U is orthogonal when one block is empty.
struct SpectralSplit {
  Matrix A, B, C;
  Matrix U;  ///< the transformation (n x n)
  int num_unstable = 0;
  Status status;
};
SpectralSplit tb01kd_unstable_first(const Matrix& A, const Matrix& B, const Matrix& C,
                                    double alpha);

}  // namespace ase
