#pragma once
/// @file
/// Balanced truncation of several plants (operating points of one model: flight conditions,
/// rotor speeds) in ONE state basis, so that the reduced models can be interpolated or
/// gain-scheduled: state k means the same thing in every reduced model.
///
/// Method (summed-Gramian balancing; Lall, Marsden and Glavaski's empirical Gramians over a
/// set of parameter samples, here with exact Gramians): with P_i, Q_i the controllability and
/// observability Gramians of plant i (inputs [u w], all outputs) in the plants' common state
/// coordinates,
///
///     P = P_1 + ... + P_N,   Q = Q_1 + ... + Q_N,
///
/// are balanced as one pair (square-root factors: the stacked factors of the plants are
/// reduced by a QR factorization, never forming P or Q), giving common Hankel singular values
/// sigma_k = sqrt(lambda_k(P Q)) and one projection (V, W^T), W^T V = I, applied to every plant:
/// A_ri = W^T A_i V, B_ri = W^T B_i, C_ri = C_i V, D_ri = D_i. Because the projection is linear
/// and shared, interpolating the reduced matrices between two plants equals reducing the
/// interpolated full model with the same basis. P and Q transform congruently under a state
/// transformation common to the plants, so the basis does not depend on the coordinates.
///
/// Guarantees: with one plant this is balanced truncation (Glover's bound holds). With several,
/// no a-priori bound holds in general (P and Q are not the Gramians of any one plant, and a
/// reduced plant may even be unstable); the bound 2 (sigma_{r+1} + ... + sigma_n) of the common
/// values is an indicator, exact when the plants excite disjoint state subspaces, and the
/// achieved error of each plant must be measured (reduction_error(); ase-reduce does it).

#include <optional>
#include <vector>

#include "asekit/linalg/slicot_reduction.hpp"
#include "asekit/reduce/reduction_result.hpp"

namespace ase {

/// Choices of common_basis_reduce(). Give exactly one of `order` and `tolerance`.
struct CommonBasisOptions {
  Balancing balancing = Balancing::balancing_free;
  std::optional<int> order;         ///< reduced order r (same for every plant)
  std::optional<double> tolerance;  ///< keep common Hankel singular values > tolerance (> 0)
  /// Stability boundary, 1/s, <= 0: every plant must have all poles with Re(lambda) < alpha.
  /// Default: default_alpha(A_i) for plant i.
  std::optional<double> alpha;
};

struct CommonBasisResult {
  Matrix V;    ///< n x r right basis shared by every plant
  Matrix Wt;   ///< r x n left basis, Wt V = I
  Vector hsv;  ///< common Hankel singular values (summed Gramians), decreasing
  /// 2 (sigma_{r+1} + ... + sigma_n): a bound on ||G_i - G_ri||_inf for one plant only.
  double bound = 0.0;
  bool bound_guaranteed = false;  ///< true when there is one plant
  /// One per plant: project(plant_i, V, Wt), method "balanced-common", states common1..commonR.
  std::vector<ReductionResult> models;
  /// Largest real part of the poles of each reduced plant, 1/s (>= 0: the reduced plant is
  /// not stable although the full one is; possible with several plants).
  std::vector<double> max_real_part;
};

/// Reduces every plant with one balancing basis (see the file comment).
/// @throws InputError when there is no plant, a plant has no input/disturbance or no output,
///   the plants differ in number or names of states, inputs, disturbances or outputs (the
///   message names the plant, 1-based, and the first difference), a plant has poles with
///   Re(lambda) >= alpha (a common basis needs stable plants; reduce an unstable plant alone
///   with balanced_reduce, which keeps its unstable part exactly), neither or both of order and
///   tolerance are given, tolerance <= 0, alpha > 0, or the order exceeds the minimal order of
///   the plants taken together.
/// @throws NumericalError when the Schur form, a Lyapunov equation or the SVD fails.
CommonBasisResult common_basis_reduce(const std::vector<StateSpace>& plants,
                                      const CommonBasisOptions& options);

}  // namespace ase
