#pragma once
/// @file
/// Eigenvalues and right eigenvectors of a real square matrix (LAPACK dgeev), the kernel of the
/// sweeps. Left eigenvectors and participation factors are in modes.hpp.

#include "core/state_space.hpp"

namespace ase {

/// A r_k = lambda_k r_k, k = 0..n-1; complex pairs appear as both members (Im > 0 first, as
/// dgeev orders them). `vectors` has unit 2-norm columns, or is empty when not requested.
struct EigenDecomposition {
  ComplexVector values;
  ComplexMatrix vectors;
};

/// dgeev with balancing; O(n^3). `with_vectors` = false skips the eigenvectors (about 2x faster).
/// @throws DimensionError when A is not square; InputError when A holds NaN/Inf;
/// NumericalError when the QR algorithm does not converge.
EigenDecomposition eigen_decomposition(const Matrix& A, bool with_vectors = true);

}  // namespace ase
