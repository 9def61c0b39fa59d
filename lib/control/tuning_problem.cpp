#include "control/tuning_problem.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>

namespace ase::control {

void TuningProblem::check() const {
  if (plants.empty()) throw InputError("tuning problem: no plants");
  if (!weights.empty() && weights.size() != plants.size())
    throw InputError("tuning problem: " + std::to_string(weights.size()) + " weights for " +
                     std::to_string(plants.size()) + " plants");
  gain.check();
  for (const auto& p : plants) {
    p.check();
    if (p.B.cols() != gain.value.rows() || p.C.rows() != gain.value.cols())
      throw DimensionError(
          "tuning problem: plant '" + p.name + "' has " + std::to_string(p.B.cols()) +
          " inputs and " + std::to_string(p.C.rows()) + " measurements, the gain is " +
          std::to_string(gain.value.rows()) + "x" + std::to_string(gain.value.cols()));
  }
}

TuningEvaluation evaluate(const TuningProblem& problem, const Eigen::VectorXd& p, bool gradients,
                          double scale) {
  const Eigen::MatrixXd K = problem.gain.gain(p);
  const auto n = p.size();
  const auto np = problem.plants.size();
  TuningEvaluation e;
  e.stable = true;
  std::vector<double> c(np);
  std::vector<Eigen::VectorXd> g(np);
  for (std::size_t i = 0; i < np; ++i) {
    const auto h = evaluate_h2(problem.plants[i], K, gradients);
    if (!h.stable) {
      e.stable = false;
      e.unstable_plant = problem.plants[i].name;
      e.unstable_real = h.max_real;
      e.objective = std::numeric_limits<double>::infinity();
      return e;
    }
    const double w = problem.weights.empty() ? 1.0 : problem.weights[i];
    e.plant_costs.push_back(h.J);
    c[i] = w * h.J / scale;
    if (gradients) g[i] = w * problem.gain.pack(h.dJ_dK) / scale;
  }
  e.gradient = Eigen::VectorXd::Zero(n);
  if (problem.aggregate == Aggregate::sum) {
    for (std::size_t i = 0; i < np; ++i) {
      e.objective += c[i];
      if (gradients) e.gradient += g[i];
    }
  } else {
    const double cmax = *std::max_element(c.begin(), c.end());
    double s = 0;
    for (double v : c) s += std::exp(problem.max_rho * (v - cmax));
    e.objective = cmax + std::log(s) / problem.max_rho;
    if (gradients)
      for (std::size_t i = 0; i < np; ++i)
        e.gradient += std::exp(problem.max_rho * (c[i] - cmax)) / s * g[i];
  }
  const int m = problem.constraint_count();
  e.constraints = Eigen::VectorXd::Zero(m);
  e.jacobian = Eigen::MatrixXd::Zero(m, n);
  for (int i = 0; i < m; ++i) {
    const auto d = evaluate_damping(problem.plants[i], K, *problem.damping);
    e.constraints(i) = d.ks;
    e.jacobian.row(i) = problem.gain.pack(d.dks_dK).transpose();
  }
  return e;
}

}  // namespace ase::control
