#pragma once
/// @file
/// Continuous algebraic Riccati equation through SLICOT SB02MD (Laub's Schur-vector method on
/// the Hamiltonian matrix), and the LQR gain built on it.

#include <Eigen/Dense>
#include <string_view>

namespace ase {

/// Outcome of a Riccati solve (maps SB02MD's INFO).
enum class RiccatiStatus {
  ok,                  ///< INFO = 0
  schur_failed,        ///< INFO = 2: the Hamiltonian could not be reduced to real Schur form
  reordering_failed,   ///< INFO = 3: the stable eigenvalues could not be reordered to the top
  no_stable_subspace,  ///< INFO = 4: fewer than n stable Hamiltonian eigenvalues (the pair is
                       ///< not stabilizable/detectable, or eigenvalues lie on the imaginary axis)
  singular_u11,        ///< INFO = 5: U11 singular, no stabilizing solution X = U21 U11^-1
};

std::string_view to_string(RiccatiStatus s);

/// Solution and diagnostics.
struct RiccatiResult {
  Eigen::MatrixXd X;  ///< symmetric stabilizing solution
  double rcond = 0;   ///< reciprocal condition number of U11 (SB02MD RCOND)
  /// Eigenvalues of the closed-loop matrix A - G X (the stable Hamiltonian eigenvalues).
  Eigen::VectorXcd closed_loop_eigenvalues;
  /// ||Q + A^T X + X A - X G X||_F / (||Q||_F + 2 ||A||_F ||X||_F + ||G||_F ||X||_F^2).
  double residual = 0;
  RiccatiStatus status = RiccatiStatus::ok;
  bool ok() const { return status == RiccatiStatus::ok; }
};

/// Solves the continuous algebraic Riccati equation
/// @f[ Q + A^T X + X A - X G X = 0 @f]
/// for the stabilizing symmetric X (eigenvalues of A - G X in the open left half plane).
/// G and Q are symmetrized. With `scaling` SLICOT's general scaling (SCAL = 'G') balances the
/// Hamiltonian by ||Q|| / ||G|| first (changes rcond, not X).
/// Cost O(n^3) on the 2n x 2n Hamiltonian.
/// @throws DimensionError when the sizes disagree; InputError on NaN/Inf entries;
/// NumericalError when a solution X that SB02MD reports as found holds NaN/Inf (overflow).
RiccatiResult solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G,
                         const Eigen::MatrixXd& Q, bool scaling = true);

/// LQR for x' = A x + B u minimizing the integral of x^T Q x + u^T R u (R > 0):
/// X from the CARE with G = B R^-1 B^T, and the gain K = R^-1 B^T X (u = -K x).
struct LqrResult {
  Eigen::MatrixXd K;      ///< nu x nx state-feedback gain, u = -K x
  RiccatiResult riccati;  ///< X, rcond, closed-loop eigenvalues of A - B K, residual, status
};

/// @throws DimensionError when sizes disagree; InputError when R is not positive definite
/// or an entry is NaN/Inf.
LqrResult lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
              const Eigen::MatrixXd& R);

}  // namespace ase
