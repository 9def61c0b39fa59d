#pragma once
/// @file
/// Lyapunov equations through SLICOT SB03MD (Bartels-Stewart on the real Schur form).

#include <Eigen/Dense>
#include <string>

namespace ase {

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
/// @throws InputError when A or Q hold NaN/Inf; NumericalError when X overflows (a nearly
/// singular op(A) with a large Q: SLICOT's scale keeps scale * X finite, X is not).
LyapunovResult solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                              LyapunovForm form = LyapunovForm::controllability,
                              TimeBase time = TimeBase::continuous,
                              const LyapunovOptions& options = {});

/// Output covariance of a stable system driven by white noise, without forming the state
/// covariance: P = C X C^T with A X + X A^T + B B^T = 0 (x' = A x + B w, E[w w^T] = I delta).
struct OutputCovarianceResult {
  Eigen::MatrixXd P;   ///< C X C^T, symmetric (already divided by `scale`)
  double scale = 1.0;  ///< SB03MY's scale factor (<= 1, 1 unless X would overflow)
  /// Relative residual of the triangular equation, ||S^T Y + Y S + b b^T||_F /
  /// (2 ||S||_F ||Y||_F + ||b b^T||_F), equal to that of A X + X A^T + B B^T = 0 up to the
  /// round-off of the (backward stable) Schur factorization.
  double residual = 0;
  Eigen::VectorXcd eigenvalues;  ///< eigenvalues of A (from the Schur form)
  LyapunovStatus status = LyapunovStatus::ok;
  bool ok() const { return status == LyapunovStatus::ok; }
};

/// C X C^T for A X + X A^T + B B^T = 0, in the Schur basis: A^T = V S V^T (LAPACK DGEES),
/// S^T Y + Y S + (V^T B)(V^T B)^T = 0 (SLICOT SB03MY, the triangular solver of SB03MD),
/// P = (C V) Y (C V)^T. With few inputs and outputs (gust: one noise input, a few outputs) this
/// skips SB03MD's two n x n congruence transformations (MB01RD) of the right-hand side and of
/// the solution: about 20% less work at n = 1000 than solve_lyapunov() followed by C X C^T.
/// @throws DimensionError when A is not square or B, C do not match it.
/// @throws InputError when A, B or C hold NaN/Inf; NumericalError when P overflows.
OutputCovarianceResult output_covariance(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                         const Eigen::MatrixXd& C);

}  // namespace ase
