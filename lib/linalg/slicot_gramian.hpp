#pragma once
/// @file
/// Square-root (Cholesky) factors of the Gramians of a stable continuous-time model with A in
/// real Schur form (SLICOT SB03OU, Hammarling's method), and SLICOT TB01ID scaling.
///
///     A P + P A^T + B B^T = 0,   P = S S^T   (controllability Gramian)
///     A^T Q + Q A + C^T C = 0,   Q = R^T R   (observability Gramian)
///
/// S and R are upper triangular. The Hankel singular values are the singular values of R S.
/// SB03OU solves the transposed form A X + X A^T (LTRANS = .TRUE.) about four times slower
/// than the plain one (its row-wise sweep), so P is obtained from the plain form of the flipped
/// model A~ = J A^T J, B~ = B^T J (J the exchange matrix): A~ is again in standardized real
/// Schur form, and A~^T Y + Y A~ + B~^T B~ = 0 with Y = U^T U gives P = J Y J = S S^T,
/// S = J U^T J upper triangular. The equations and the result are the same.

#include "asekit/core/state_space.hpp"
#include "asekit/linalg/slicot_status.hpp"

namespace ase {

/// Factors of both Gramians and the SB03OU status of the first solve that failed.
struct GramianFactors {
  Matrix S;  ///< n x n upper triangular, P = S S^T
  Matrix R;  ///< n x n upper triangular, Q = R^T R
  Status status;
};

/// Factors of the Gramians of (A, B, C), A in standardized real Schur form (as DGEES, TB01KD
/// return it) with every eigenvalue in the open left half plane.
/// status.info = 2: A is not stable; iwarn = 1: A is only just stable (SB03OU INFO = 1,
/// perturbed values used). @throws DimensionError when the sizes do not fit.
GramianFactors gramian_factors_schur(const Matrix& A, const Matrix& B, const Matrix& C);

/// TB01ID (JOB = 'A'): diagonal similarity D that balances the rows and columns of
/// [A B; C 0]: A <- D^-1 A D, B <- D^-1 B, C <- C D (in place). Returns diag(D).
Vector tb01id_scale(Matrix& A, Matrix& B, Matrix& C);

}  // namespace ase
