#pragma once
/// @file
/// Solvers of a TuningProblem: Ipopt (interior point, exact gradients, limited-memory BFGS
/// Hessian) and NLopt (derivative-free COBYLA / BOBYQA, and a multi-start of the local method).
/// Both start from problem.gain.value (the file's start or an LQR design) and report the status,
/// the best point found and the evaluations used; a failure is reported, never silent.

#include "asekit/control/tuning_problem.hpp"

#include <functional>
#include <string>
#include <vector>

namespace ase {

enum class SolverKind { ipopt, cobyla, bobyqa, multistart };

struct SolverOptions {
  SolverKind kind = SolverKind::ipopt;
  double tolerance = 1e-10;   ///< Ipopt tol / NLopt relative x and f tolerance
  int max_iterations = 500;   ///< Ipopt iterations / NLopt evaluations per local run
  int starts = 8;             ///< multistart: number of local runs (first from the start point)
  double start_spread = 0.5;  ///< multistart: relative perturbation of the start point
  unsigned seed = 1;
  /// Called after every accepted iterate / evaluation (progress display); may be empty. It may
  /// throw Cancelled (core/cancellation.hpp): the optimizer stops and solve() rethrows it.
  std::function<void(int iteration, double objective)> progress;
};

struct HistoryRow {
  int iteration = 0;
  int evaluations = 0;
  double objective = 0;       ///< unscaled aggregated objective
  double max_constraint = 0;  ///< largest constraint value (0 if none)
};

/// A constraint value above this at the best point makes the problem infeasible (TuningResult).
inline constexpr double kFeasibilityTolerance = 1e-6;
/// The solvers stop when the best constraint violation (above kFeasibilityTolerance) has not
/// decreased by 0.1 % over this many evaluations: the constraints cannot be met from here.
inline constexpr int kStallEvaluations = 300;

struct TuningResult {
  bool success = false;
  std::string status;  ///< solver's own status text; "infeasible: ..." (below)
  /// The best point violates a constraint by more than kFeasibilityTolerance: success is false,
  /// the status names the constraint and its value (the solver's status follows in brackets).
  /// Infeasible means the solver converged to, or stalled at, that point; a point still violated
  /// when an iteration limit ends the run has success false, infeasible false and the
  /// violated constraint below.
  bool infeasible = false;
  std::string violated_constraint;  ///< largest violation at the best point ("" if none)
  double violation = 0;             ///< its value (> kFeasibilityTolerance), else 0
  bool stalled = false;             ///< stopped early because the violation stopped decreasing
  Eigen::VectorXd parameters;       ///< best feasible-or-least-infeasible point found
  Eigen::MatrixXd gain;             ///< static part K (nu x ny) at `parameters`
  Eigen::MatrixXd controller_gain;  ///< augmented K_a = [D_c C_c; B_c A_c] (controller_element.hpp)
  /// Constraints violated at the start ("PLANT: damping = 0.03 > 0"); the solvers start from an
  /// infeasible point then (Ipopt restores feasibility, COBYLA penalizes), reported, not hidden.
  std::vector<std::string> start_violations;
  double objective = 0;  ///< unscaled aggregated objective at `parameters`
  Eigen::VectorXd constraints;
  int evaluations = 0;  ///< objective evaluations
  int gradient_evaluations = 0;
  std::vector<HistoryRow> history;
};

/// Infeasible constraints (a damping or RMS requirement no controller of the structure meets)
/// end in TuningResult::infeasible with the constraint named, early when the violation stalls
/// (kStallEvaluations), instead of running to the iteration limit.
/// @throws NumericalError when a plant's closed loop is unstable at the start (the message names
/// the plant and its largest real part and suggests the LQR start); InputError on a bad problem.
TuningResult solve(const TuningProblem& problem, const SolverOptions& options = {});

/// Full-state LQR reference design u = K x (K = -R^-1 B^T X) of one plant, as a start point.
/// @throws NumericalError when SB02MD fails (status text).
Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

/// LQG reference controller (separation principle, SLICOT SB02MD for both Riccati equations):
/// LQR gain K = -R^-1 B^T X (u = +K x_hat) and Kalman gain L = Y C^T Rn^-1 from
///   A Y + Y A^T - Y C^T Rn^-1 C Y + Qn = 0   (Qn = G W G^T, process noise; Rn > 0 sensor noise),
/// giving the controller x_hat' = (A + B K - L C) x_hat + L y, u = K x_hat
/// (A_c, B_c, C_c, D_c = 0; closed-loop eigenvalues = eig(A + B K) and eig(A - L C)).
/// Usable as the start of a `state_space` controller element.
/// @throws NumericalError when a Riccati solve fails (status text); DimensionError on sizes.
Realization lqg_controller(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& C, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R, const Eigen::MatrixXd& Qn,
                           const Eigen::MatrixXd& Rn);

}  // namespace ase
