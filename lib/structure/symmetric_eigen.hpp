#pragma once
/// @file
/// Lowest eigenpairs of K x = lambda M x (K symmetric, M symmetric positive definite):
/// dense LAPACK dsygvd, or shift-invert Lanczos (Spectra) on a CHOLMOD factorization.

#include <Eigen/SparseCore>

#include "asekit/core/state_space.hpp"

namespace ase {

/// Eigenvalues ascending, eigenvectors M-orthonormal (columns).
struct SymmetricModes {
  Vector lambda;
  Matrix vectors;
};

/// All eigenpairs by LAPACK dsygvd, the lowest `count` returned. Throws NumericalError when M
/// is not positive definite.
SymmetricModes lowest_modes_dense(const Matrix& M, const Matrix& K, int count);

/// The `count` eigenvalues nearest `shift` (rad^2/s^2) above it, by Spectra's
/// SymGEigsShiftSolver with (K - shift M)^-1 applied through CHOLMOD (LL^T, so K - shift M
/// must be positive definite: choose shift below the lowest eigenvalue; a negative shift
/// handles rigid-body modes). Throws NumericalError on factorization or convergence failure.
SymmetricModes lowest_modes_sparse(const Eigen::SparseMatrix<double>& M,
                                   const Eigen::SparseMatrix<double>& K, int count, double shift);

}  // namespace ase
