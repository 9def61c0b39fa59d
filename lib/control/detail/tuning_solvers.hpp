#pragma once
/// @file
/// Internal to lib/control: the bookkeeping shared by the Ipopt and NLopt adapters.

#include <exception>

#include "asekit/control/tuning_solvers.hpp"

namespace ase::detail {

/// Counts evaluations, keeps the best point (feasible first, then least infeasible) and the
/// convergence history.
struct Tracker {
  const SolverOptions& options;
  TuningResult result;
  double best_violation = std::numeric_limits<double>::infinity();
  int iteration = 0;
  double stall_reference = std::numeric_limits<double>::infinity();
  int last_improvement = 0;        ///< evaluations at the last 0.1 % decrease of the violation
  bool solver_infeasible = false;  ///< the solver itself reported local infeasibility
  std::exception_ptr cancelled;    ///< Cancelled thrown by the progress hook (rethrown by solve)

  void record(const Eigen::VectorXd& p, const TuningEvaluation& e, double scale, bool gradient);
  void iterate(int iter);
  /// The best violation is above kFeasibilityTolerance and has not decreased by 0.1 % over
  /// kStallEvaluations evaluations: the adapters stop.
  bool stalled() const;
  /// Stalled, or the progress hook threw Cancelled: the adapters stop their optimizer.
  bool stop() const { return stalled() || cancelled; }
};

void run_ipopt(const TuningProblem& pb, const SolverOptions& o, double scale, Tracker& t);
void run_nlopt(const TuningProblem& pb, const SolverOptions& o, double scale, Tracker& t);

}  // namespace ase::detail
