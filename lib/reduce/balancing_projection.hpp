#pragma once
/// @file
/// The balancing projection shared by balanced truncation of one model and of several models
/// in a common basis: from square-root factors of the Gramians, P = S S^T and Q = R^T R, the
/// singular value decomposition R S = U Sigma V^T gives the Hankel singular values
/// sigma_k = sqrt(lambda_k(P Q)) (diagonal of Sigma) and the truncation matrices
///
///     square root (Tombs-Postlethwaite):  Tr = S V1 Sigma1^-1/2,  Tl = Sigma1^-1/2 U1^T R
///     balancing-free (Varga):             Tr = orth(S V1),  Tl = (Y^T Tr)^-1 Y^T,  Y = orth(R^T
///     U1)
///
/// with U1, V1 the first r singular vectors. Tl Tr = I; both variants span the same subspaces,
/// so the reduced transfer function Cr (sI - Tl A Tr)^-1 Tl B is the same. Square root: the
/// reduced model is balanced with Gramians Sigma1. The SVD is LAPACK DGESDD (divide and conquer,
/// DGESVD if it fails to converge), the product R S BLAS DTRMM.

#include <optional>

#include "asekit/core/state_space.hpp"
#include "asekit/linalg/slicot_reduction.hpp"

namespace ase {

/// How the reduced order is chosen. Exactly one of `order` and `tolerance` is used.
struct OrderSelection {
  std::optional<int> order;         ///< fixed order r (0 <= r <= n)
  std::optional<double> tolerance;  ///< keep sigma_k > max(tolerance, n eps sigma_1)
};

struct BalancingProjection {
  Vector hsv;             ///< all singular values of R S, decreasing (size n)
  int order = 0;          ///< r
  int minimal_order = 0;  ///< number of sigma_k > n eps sigma_1 (order of a minimal realization)
  Matrix Tr;              ///< n x r right basis (V)
  Matrix Tl;              ///< r x n left basis (W^T), Tl Tr = I_r
};

/// Balancing projection from the Gramian factors. R must be upper triangular (n x n); S is any
/// n x n matrix with P = S S^T. A fixed order above minimal_order is returned as asked (the
/// caller decides whether that is an error); the tolerance selection never exceeds it.
/// @throws DimensionError when the sizes do not fit; NumericalError when the SVD fails.
BalancingProjection balancing_projection(const Matrix& S, const Matrix& R,
                                         const OrderSelection& select, Balancing balancing);

}  // namespace ase
