#include "asekit/control/tuning_solvers.hpp"

#include "asekit/control/detail/tuning_solvers.hpp"
#include "asekit/core/cancellation.hpp"
#include "asekit/core/error.hpp"
#include "asekit/linalg/riccati.hpp"

#include <cmath>
#include <sstream>

namespace ase {

namespace detail {

void Tracker::record(const Eigen::VectorXd& p, const TuningEvaluation& e, double scale,
                     bool gradient) {
  ++result.evaluations;
  if (gradient) ++result.gradient_evaluations;
  if (!e.stable) return;
  const double viol = e.constraints.size() ? std::max(0.0, e.constraints.maxCoeff()) : 0.0;
  if (viol < stall_reference * (1 - 1e-3)) {
    stall_reference = viol;
    last_improvement = result.evaluations;
  }
  const double f = e.objective * scale;
  const bool better =
      viol < best_violation - 1e-12 || (viol <= best_violation + 1e-12 && f < result.objective);
  if (result.parameters.size() == 0 || better) {
    best_violation = std::min(best_violation, viol);
    result.parameters = p;
    result.objective = f;
    result.constraints = e.constraints;
  }
  HistoryRow row;
  row.iteration = iteration;
  row.evaluations = result.evaluations;
  row.objective = f;
  row.max_constraint = e.constraints.size() ? e.constraints.maxCoeff() : 0.0;
  result.history.push_back(row);
}

bool Tracker::stalled() const {
  return best_violation > kFeasibilityTolerance &&
         result.evaluations - last_improvement >= kStallEvaluations;
}

void Tracker::iterate(int iter) {
  iteration = iter;
  if (!options.progress || cancelled) return;
  try {  // not through the optimizer's C code: the adapters stop it, solve() rethrows
    options.progress(iter, result.objective);
  } catch (const Cancelled&) {
    cancelled = std::current_exception();
  }
}

}  // namespace detail

TuningResult solve(const TuningProblem& problem, const SolverOptions& options) {
  problem.check();
  const Eigen::VectorXd p0 = problem.parameters();
  const TuningEvaluation e0 = evaluate(problem, p0, false);
  if (!e0.stable) {
    std::ostringstream msg;
    msg << "tuning: the closed loop of plant '" << e0.unstable_plant
        << "' is unstable at the starting gain (largest real part " << e0.unstable_real
        << " 1/s); the H2 cost is infinite there. Start from a stabilizing gain, e.g. the LQR "
           "design (ase-tune: start: lqr, or ase-tune --lqr PLANT)";
    throw NumericalError(msg.str());
  }
  const double scale = e0.objective > 0 ? e0.objective : 1.0;
  detail::Tracker t{options,
                    {},
                    std::numeric_limits<double>::infinity(),
                    0,
                    std::numeric_limits<double>::infinity(),
                    0,
                    false,
                    {}};
  const auto names = problem.constraint_names();
  for (Eigen::Index i = 0; i < e0.constraints.size(); ++i)
    if (e0.constraints(i) > 0)
      t.result.start_violations.push_back(names[static_cast<std::size_t>(i)] + " = " +
                                          std::to_string(e0.constraints(i)) + " > 0");
  if (options.kind == SolverKind::ipopt)
    detail::run_ipopt(problem, options, scale, t);
  else
    detail::run_nlopt(problem, options, scale, t);
  if (t.cancelled) std::rethrow_exception(t.cancelled);
  const bool stalled = t.stalled();
  const bool solver_infeasible = t.solver_infeasible;
  TuningResult r = std::move(t.result);
  if (r.parameters.size() == 0) r.parameters = p0;
  // Violated at the best point: infeasible when the solver converged there or the violation
  // stalled; after an iteration limit it is only "not yet feasible" (the status says why).
  Eigen::Index worst = 0;
  if (r.constraints.size() > 0 && r.constraints.maxCoeff(&worst) > kFeasibilityTolerance) {
    r.violated_constraint = names[static_cast<std::size_t>(worst)];
    r.violation = r.constraints(worst);
    r.stalled = stalled;
    r.infeasible = stalled || r.success || solver_infeasible;
    r.success = false;
  }
  if (r.infeasible) {
    std::ostringstream msg;
    msg << "infeasible: constraint '" << r.violated_constraint << "' = " << r.violation
        << " > 0 at the best point found after " << r.evaluations << " evaluations"
        << (stalled ? " (stopped: the violation no longer decreased)" : "") << " [" << r.status
        << "]";
    r.status = msg.str();
  }
  const ControllerStructure ctrl = problem.controller();
  r.controller_gain = ctrl.augmented_gain(r.parameters);
  r.gain = r.controller_gain.topLeftCorner(problem.gain.value.rows(), problem.gain.value.cols());
  return r;
}

Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const auto l = lqr(A, B, Q, R);
  if (!l.riccati.ok())
    throw NumericalError("LQR design failed: SB02MD " + std::string(to_string(l.riccati.status)));
  return -l.K;  // asekit's feedback convention is u = +K y
}

Realization lqg_controller(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& C, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R, const Eigen::MatrixXd& Qn,
                           const Eigen::MatrixXd& Rn) {
  const Eigen::MatrixXd K = lqr_gain(A, B, Q, R);
  if (C.cols() != A.rows() || Rn.rows() != C.rows() || Rn.cols() != C.rows() ||
      Qn.rows() != A.rows() || Qn.cols() != A.rows())
    throw DimensionError("LQG: C is " + std::to_string(C.rows()) + "x" + std::to_string(C.cols()) +
                         ", Qn " + std::to_string(Qn.rows()) + "x" + std::to_string(Qn.cols()) +
                         ", Rn " + std::to_string(Rn.rows()) + "x" + std::to_string(Rn.cols()) +
                         " for " + std::to_string(A.rows()) + " states");
  const Eigen::MatrixXd RnInv = Rn.inverse();
  // Filter Riccati equation = the control one for (A^T, C^T).
  const auto f = solve_care(A.transpose(), C.transpose() * RnInv * C, Qn);
  if (!f.ok())
    throw NumericalError("LQG Kalman filter: SB02MD " + std::string(to_string(f.status)));
  const Eigen::MatrixXd L = f.X * C.transpose() * RnInv;
  Realization r;
  r.A = A + B * K - L * C;
  r.B = L;
  r.C = K;
  r.D = Eigen::MatrixXd::Zero(B.cols(), C.rows());
  return r;
}

}  // namespace ase
