#pragma once
/// @file
/// State transition matrices of x' = A(t) x over azimuth steps.
///
/// Each step [t_k, t_k+1] is integrated with the fourth-order Magnus method (two Gauss
/// points, Omega = h/2 (A_1 + A_2) + sqrt(3)/12 h^2 [A_2, A_1], Phi = exp(Omega)), which is
/// exact for constant A and keeps strongly damped modes (the exponential of a stiff matrix is
/// formed by scaling and squaring, not by an explicit recursion). Error control by step
/// doubling: a sub-interval is accepted when one step and two half steps agree within the
/// tolerance (relative, max-norm), and the two-half-step result is improved by Richardson
/// extrapolation (local order 6).

#include <functional>
#include <vector>

#include "core/state_space.hpp"

namespace ase {

/// A(psi): the state matrix at azimuth psi (rad); time t = psi / Omega.
using AzimuthFunction = std::function<Matrix(double psi)>;

struct TransitionOptions {
  int steps = 360;          ///< azimuth steps over one revolution (the product has this many factors)
  double tolerance = 1e-11; ///< relative local error per step
  int max_depth = 16;       ///< largest number of halvings of one step
};

/// Phi_k = Phi(t_k+1, t_k) for k = 0..steps-1, t_k = k T / steps, T = 2 pi / omega.
/// Throws InputError for steps < 1 or omega <= 0, NumericalError when the error control fails
/// (step halved max_depth times) or A(psi) is not finite.
std::vector<Matrix> step_transition_matrices(const AzimuthFunction& A, int n, double omega,
                                             const TransitionOptions& options = {});

}  // namespace ase
