// Ipopt 3.11 adapter of a TuningProblem (private to the control domain).
#include "asekit/control/detail/tuning_solvers.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <cmath>

namespace ase::detail {

namespace {

using Ipopt::Index;
using Ipopt::Number;

class TuningTnlp : public Ipopt::TNLP {
 public:
  TuningTnlp(const TuningProblem& pb, double scale, Tracker& t) : pb_(pb), scale_(scale), t_(t) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = pb_.parameter_count();
    m = pb_.constraint_count();
    nnz_jac = n * m;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    const Eigen::VectorXd lo = pb_.lower_bounds(), up = pb_.upper_bounds();
    for (Index i = 0; i < n; ++i) {
      xl[i] = std::isfinite(lo(i)) ? lo(i) : -2e19;
      xu[i] = std::isfinite(up(i)) ? up(i) : 2e19;
    }
    for (Index i = 0; i < m; ++i) {
      gl[i] = -2e19;
      gu[i] = 0;
    }
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    const Eigen::VectorXd p0 = pb_.parameters();
    for (Index i = 0; i < n; ++i) x[i] = p0(i);
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    const auto& e = at(n, x);
    if (!e.stable) return false;  // Ipopt shortens the step
    f = e.objective;
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    const auto& e = at(n, x);
    if (!e.stable) return false;
    for (Index i = 0; i < n; ++i) g[i] = e.gradient(i);
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const auto& e = at(n, x);
    if (!e.stable) return false;
    for (Index i = 0; i < m; ++i) g[i] = e.constraints(i);
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* row, Index* col,
                  Number* v) override {
    if (v == nullptr) {
      Index k = 0;
      for (Index i = 0; i < m; ++i)
        for (Index j = 0; j < n; ++j, ++k) {
          row[k] = i;
          col[k] = j;
        }
      return true;
    }
    const auto& e = at(n, x);
    if (!e.stable) return false;
    Index k = 0;
    for (Index i = 0; i < m; ++i)
      for (Index j = 0; j < n; ++j) v[k++] = e.jacobian(i, j);
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    t_.iterate(iter);
    return !t_.stop();  // false stops Ipopt (User_Requested_Stop)
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {}

 private:
  // One cached evaluation (objective, gradient, constraints at the same x share it).
  const TuningEvaluation& at(Index n, const Number* x) {
    Eigen::Map<const Eigen::VectorXd> p(x, n);
    if (!have_ || p != x_) {
      x_ = p;
      have_ = true;
      cache_ = evaluate(pb_, x_, true, scale_);
      t_.record(x_, cache_, scale_, true);
    }
    return cache_;
  }
  const TuningProblem& pb_;
  double scale_;
  Tracker& t_;
  bool have_ = false;
  Eigen::VectorXd x_;
  TuningEvaluation cache_;
};

std::string status_text(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Ipopt: solve succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Ipopt: solved to acceptable level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Ipopt: infeasible problem detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Ipopt: search direction too small";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Ipopt: maximum iterations exceeded";
    case Ipopt::Restoration_Failed:
      return "Ipopt: restoration failed";
    case Ipopt::Error_In_Step_Computation:
      return "Ipopt: error in step computation";
    case Ipopt::Invalid_Number_Detected:
      return "Ipopt: invalid number detected";
    case Ipopt::User_Requested_Stop:
      return "Ipopt: stopped (the constraint violation no longer decreased)";
    default:
      return "Ipopt: return status " + std::to_string(static_cast<int>(s));
  }
}

}  // namespace

void run_ipopt(const TuningProblem& pb, const SolverOptions& o, double scale, Tracker& t) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", o.tolerance);
  app->Options()->SetIntegerValue("max_iter", o.max_iterations);
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    t.result.status = "Ipopt: initialization failed";
    return;
  }
  Ipopt::SmartPtr<Ipopt::TNLP> nlp = new TuningTnlp(pb, scale, t);
  const auto s = app->OptimizeTNLP(nlp);
  t.result.status = status_text(s);
  t.result.success = s == Ipopt::Solve_Succeeded || s == Ipopt::Solved_To_Acceptable_Level;
  t.solver_infeasible = s == Ipopt::Infeasible_Problem_Detected;
}

}  // namespace ase::detail
