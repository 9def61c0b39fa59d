#pragma once
/// @file
/// L-infinity norm of a continuous-time model through SLICOT AB13DD (Bruinsma-Steinbuch
/// two-step Hamiltonian iteration):  ||G||_inf = sup_w sigma_max(C (jw I - A)^-1 B + D).
/// For a stable model this is the H-infinity norm. The norm is infinite when A has an
/// eigenvalue on the imaginary axis; the status then reports the failure.

#include "asekit/core/state_space.hpp"
#include "asekit/linalg/slicot_status.hpp"

namespace ase {

/// Peak gain and where it occurs.
struct LinfNorm {
  double norm = 0.0;            ///< largest singular value of G(jw) over w
  double peak_frequency = 0.0;  ///< w of the peak, rad/s; +infinity when the peak is at w -> inf
  Status status;
};

/// AB13DD with E = I. `tol` is the relative accuracy of the norm (0 <= tol < 1; SLICOT
/// iterates until the bracket is within tol). @throws DimensionError on inconsistent sizes.
LinfNorm linf_norm(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                   double tol = 1e-10);

}  // namespace ase
