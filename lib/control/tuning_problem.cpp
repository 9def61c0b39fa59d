#include "asekit/control/tuning_problem.hpp"

#include "asekit/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace ase {

void TuningProblem::check() const {
  if (plants.empty()) throw InputError("tuning problem: no plants");
  if (!weights.empty() && weights.size() != plants.size())
    throw InputError("tuning problem: " + std::to_string(weights.size()) + " weights for " +
                     std::to_string(plants.size()) + " plants");
  gain.check();
  for (const auto& e : elements)
    e.check(static_cast<int>(gain.value.cols()), static_cast<int>(gain.value.rows()));
  for (const auto& p : plants) {
    p.check();
    if (p.B.cols() != gain.value.rows() || p.C.rows() != gain.value.cols())
      throw DimensionError(
          "tuning problem: plant '" + p.name + "' has " + std::to_string(p.B.cols()) +
          " inputs and " + std::to_string(p.C.rows()) + " measurements, the gain is " +
          std::to_string(gain.value.rows()) + "x" + std::to_string(gain.value.cols()));
  }
}

int TuningProblem::constraint_count() const {
  int m = 0;
  for (const auto& p : plants) m += (damping ? 1 : 0) + static_cast<int>(p.rms_limits.size());
  return m;
}

std::vector<std::string> TuningProblem::constraint_names() const {
  std::vector<std::string> names;
  for (const auto& p : plants) {
    if (damping) names.push_back(p.name + ": damping");
    for (Eigen::Index i = 0; i < p.rms_limits.size(); ++i)
      names.push_back(
          p.name + ": rms " +
          (p.rms_names.empty() ? std::to_string(i) : p.rms_names[static_cast<std::size_t>(i)]));
  }
  return names;
}

TuningEvaluation evaluate(const TuningProblem& problem, const Eigen::VectorXd& p, bool gradients,
                          double scale) {
  const ControllerStructure ctrl = problem.controller();
  const Eigen::MatrixXd K = ctrl.augmented_gain(p);
  const auto n = p.size();
  const auto np = problem.plants.size();
  TuningEvaluation e;
  e.stable = true;
  std::vector<double> c(np);
  std::vector<Eigen::VectorXd> g(np);
  std::vector<H2Plant> plants;
  std::vector<Eigen::MatrixXd> covariances;
  for (std::size_t i = 0; i < np; ++i) {
    plants.push_back(ctrl.augment(problem.plants[i]));
    auto h = evaluate_h2(plants.back(), K, gradients);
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
    if (gradients) g[i] = w * ctrl.chain(p, h.dJ_dK) / scale;
    covariances.push_back(std::move(h.P));
  }
  e.gradient = Eigen::VectorXd::Zero(n);
  if (problem.aggregate == Aggregate::sum) {
    for (std::size_t i = 0; i < np; ++i) {
      e.objective += c[i];
      if (gradients) e.gradient += g[i];
    }
  } else {
    // Plants of weight 0 (constraint-only, e.g. gain-margin copies) stay out of the max.
    auto counted = [&](std::size_t i) {
      return problem.weights.empty() || problem.weights[i] != 0;
    };
    double cmax = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < np; ++i)
      if (counted(i)) cmax = std::max(cmax, c[i]);
    double s = 0;
    for (std::size_t i = 0; i < np; ++i)
      if (counted(i)) s += std::exp(problem.max_rho * (c[i] - cmax));
    e.objective = std::isfinite(cmax) ? cmax + std::log(s) / problem.max_rho : 0.0;
    if (gradients && std::isfinite(cmax))
      for (std::size_t i = 0; i < np; ++i)
        if (counted(i)) e.gradient += std::exp(problem.max_rho * (c[i] - cmax)) / s * g[i];
  }
  const int m = problem.constraint_count();
  e.constraints = Eigen::VectorXd::Zero(m);
  e.jacobian = Eigen::MatrixXd::Zero(m, n);
  int row = 0;
  for (std::size_t i = 0; i < np; ++i) {
    if (problem.damping) {
      const auto d = evaluate_damping(plants[i], K, *problem.damping);
      e.constraints(row) = d.ks;
      if (gradients) e.jacobian.row(row) = ctrl.chain(p, d.dks_dK).transpose();
      ++row;
    }
    const auto r = evaluate_rms_limits(plants[i], K, covariances[i], gradients);
    for (Eigen::Index k = 0; k < r.g.size(); ++k, ++row) {
      e.constraints(row) = r.g(k);
      if (gradients)
        e.jacobian.row(row) = ctrl.chain(p, r.dg_dK[static_cast<std::size_t>(k)]).transpose();
    }
  }
  return e;
}

}  // namespace ase
