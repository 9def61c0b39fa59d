#pragma once
/// @file
/// Lyapunov equations through SLICOT SB03MD (Bartels-Stewart on the real Schur form).

#include <Eigen/Dense>
#include <string>

namespace ase::linalg {

/// Which of the two transposed forms of the equation is solved.
enum class LyapunovForm {
  /// Continuous: A X + X A^T + Q = 0 (state covariance of x' = A x + w, E[w w^T] = Q delta).
  /// Discrete:   A X A^T - X + Q = 0.
  controllability,
  /// Continuous: A^T X + X A + Q = 0 (observability Gramian for Q = C^T C).
  /// Discrete:   A^T X A - X + Q = 0.
  observability,
};

/// Continuous- or discrete-time equation.
enum class TimeBase { continuous, discrete };

/// Outcome of a Lyapunov solve (maps SB03MD's INFO).
enum class LyapunovStatus {
  ok,            ///< INFO = 0
  perturbed,     ///< INFO = N+1: A and -A^T (continuous) or A and 1/A (discrete) share or
                 ///< nearly share eigenvalues; SLICOT used perturbed values, X is unreliable
  schur_failed,  ///< INFO in 1..N: the QR algorithm did not converge (DGEES)
};

std::string_view to_string(LyapunovStatus s);

struct LyapunovOptions {
  /// Also estimate sep(op(A), -op(A)^T) and a forward error bound (SB03MD JOB = 'B');
  /// costs several extra triangular Lyapunov solves.
  bool estimate_separation = false;
};

/// Solution and diagnostics.
struct LyapunovResult {
  Eigen::MatrixXd X;       ///< symmetric solution (already divided by `scale`)
  double scale = 1.0;      ///< SB03MD's scale factor (<= 1, 1 unless X would overflow)
  double separation = -1;  ///< estimated separation; -1 when not requested
  double forward_error =
      -1;  ///< estimated relative Frobenius error bound of X; -1 when not requested
  /// Relative residual ||A X + X A^T + Q||_F / (2 ||A||_F ||X||_F + ||Q||_F) (form as solved).
  double residual = 0;
  Eigen::VectorXcd eigenvalues;  ///< eigenvalues of A (from the Schur form)
  LyapunovStatus status = LyapunovStatus::ok;
  bool ok() const { return status == LyapunovStatus::ok; }
};

/// Solves the Lyapunov equation of the chosen form and time base with symmetric Q.
///
/// Cost O(n^3): one real Schur decomposition of A plus a triangular solve. Q is symmetrized
/// ((Q + Q^T)/2) before the solve. A stable A (continuous: Re(lambda) < 0; discrete:
/// |lambda| < 1) and Q >= 0 give X >= 0, but the solve only needs lambda_i + lambda_j != 0
/// (continuous) or lambda_i lambda_j != 1 (discrete).
///
/// @throws DimensionError when A is not square or Q does not match it.
/// @throws InputError when A or Q hold NaN/Inf.
LyapunovResult solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                              LyapunovForm form = LyapunovForm::controllability,
                              TimeBase time = TimeBase::continuous,
                              const LyapunovOptions& options = {});

}  // namespace ase::linalg
