// NLopt adapter of a TuningProblem: COBYLA (constraints), BOBYQA (bounds only), and a
// multi-start of the local method from random perturbations of the start point.
#include "asekit/control/detail/tuning_solvers.hpp"

#include <nlopt.h>

#include <cmath>
#include <random>

namespace ase::detail {

namespace {

struct Context {
  const TuningProblem& pb;
  double scale;
  Tracker& t;
  int last_constraint_eval = -1;
  TuningEvaluation cache;
  Eigen::VectorXd x;
  nlopt_opt opt = nullptr;  ///< the running local optimizer (forced stop on a stall)
};

const TuningEvaluation& at(Context& c, unsigned n, const double* x) {
  Eigen::Map<const Eigen::VectorXd> p(x, n);
  if (c.x.size() != static_cast<Eigen::Index>(n) || p != c.x) {
    c.x = p;
    c.cache = evaluate(c.pb, c.x, false, c.scale);
    c.t.record(c.x, c.cache, c.scale, false);
    c.t.iterate(c.t.result.evaluations);
    if (c.opt && c.t.stop()) nlopt_force_stop(c.opt);
  }
  return c.cache;
}

double objective(unsigned n, const double* x, double*, void* data) {
  const auto& e = at(*static_cast<Context*>(data), n, x);
  return e.stable ? e.objective : HUGE_VAL;
}

void constraints(unsigned m, double* result, unsigned n, const double* x, double*, void* data) {
  const auto& e = at(*static_cast<Context*>(data), n, x);
  for (unsigned i = 0; i < m; ++i) result[i] = e.stable ? e.constraints(i) : HUGE_VAL;
}

const char* result_text(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
      return "success";
    case NLOPT_STOPVAL_REACHED:
      return "stopval reached";
    case NLOPT_FTOL_REACHED:
      return "ftol reached";
    case NLOPT_XTOL_REACHED:
      return "xtol reached";
    case NLOPT_MAXEVAL_REACHED:
      return "maximum evaluations reached";
    case NLOPT_MAXTIME_REACHED:
      return "maximum time reached";
    case NLOPT_FAILURE:
      return "generic failure";
    case NLOPT_INVALID_ARGS:
      return "invalid arguments";
    case NLOPT_OUT_OF_MEMORY:
      return "out of memory";
    case NLOPT_ROUNDOFF_LIMITED:
      return "roundoff limited";
    case NLOPT_FORCED_STOP:
      return "forced stop";
    default:
      break;
  }
  return "unknown result";
}

nlopt_result local_run(Context& c, const SolverOptions& o, Eigen::VectorXd& x) {
  const unsigned n = static_cast<unsigned>(x.size());
  const unsigned m = static_cast<unsigned>(c.pb.constraint_count());
  const bool bobyqa = o.kind == SolverKind::bobyqa;
  nlopt_opt opt = nlopt_create(bobyqa ? NLOPT_LN_BOBYQA : NLOPT_LN_COBYLA, n);
  Eigen::VectorXd lo = c.pb.lower_bounds(), up = c.pb.upper_bounds();
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, up.data());
  nlopt_set_min_objective(opt, objective, &c);
  if (m > 0) {
    Eigen::VectorXd tol = Eigen::VectorXd::Constant(m, 1e-8);
    nlopt_add_inequality_mconstraint(opt, m, constraints, &c, tol.data());
  }
  nlopt_set_xtol_rel(opt, o.tolerance);
  nlopt_set_ftol_rel(opt, o.tolerance);
  nlopt_set_maxeval(opt, o.max_iterations);
  Eigen::VectorXd step = (0.1 * x.cwiseAbs()).cwiseMax(0.05);
  nlopt_set_initial_step(opt, step.data());
  double f = 0;
  c.opt = opt;
  const nlopt_result r = nlopt_optimize(opt, x.data(), &f);
  c.opt = nullptr;
  nlopt_destroy(opt);
  return r;
}

}  // namespace

void run_nlopt(const TuningProblem& pb, const SolverOptions& o, double scale, Tracker& t) {
  Context c{pb, scale, t, -1, {}, {}, nullptr};
  if (o.kind == SolverKind::bobyqa && pb.constraint_count() > 0) {
    t.result.status = "NLopt BOBYQA handles bounds only: use COBYLA for damping constraints";
    return;
  }
  const Eigen::VectorXd p0 = pb.parameters();
  const int runs = o.kind == SolverKind::multistart ? std::max(1, o.starts) : 1;
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int ok_runs = 0;
  std::string last;
  for (int k = 0; k < runs; ++k) {
    Eigen::VectorXd x = p0;
    if (k > 0)
      for (Eigen::Index i = 0; i < x.size(); ++i)
        x(i) += o.start_spread * std::max(std::abs(p0(i)), 0.1) * u(rng);
    x = x.cwiseMax(pb.lower_bounds()).cwiseMin(pb.upper_bounds());
    if (!evaluate(pb, x, false).stable) continue;  // a perturbed start that does not stabilize
    const nlopt_result r = local_run(c, o, x);
    last = result_text(r);
    if (r > 0) ++ok_runs;
    if (t.stop()) break;  // infeasible (further starts only repeat the stall) or cancelled
  }
  const char* name = o.kind == SolverKind::bobyqa ? "BOBYQA" : "COBYLA";
  t.result.success = ok_runs > 0 && t.best_violation <= 1e-6;
  t.result.status = std::string("NLopt ") + name +
                    (runs > 1 ? " multistart (" + std::to_string(ok_runs) + "/" +
                                    std::to_string(runs) + " runs converged): "
                              : ": ") +
                    last;
}

}  // namespace ase::detail
