#pragma once
/// @file
/// A gain-tuning problem over several plants (flight conditions): one structured gain, the
/// weighted H2 costs of the plants combined by a sum or a smooth max, and per-plant damping
/// constraints (KS envelope, damping_constraint.hpp). Solvers: tuning_solvers.hpp.

#include "control/damping_constraint.hpp"
#include "control/h2_cost.hpp"
#include "control/structured_gain.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ase::control {

enum class Aggregate {
  sum,         ///< J = sum_i w_i J_i
  smooth_max,  ///< J = KS_rho(w_i J_i) = max + log(sum exp(rho (w_i J_i - max)))/rho
};

struct TuningProblem {
  std::vector<H2Plant> plants;  ///< all share nu (inputs) and ny (measurements)
  std::vector<double> weights;  ///< one per plant (empty = all 1)
  Aggregate aggregate = Aggregate::sum;
  double max_rho = 20;  ///< KS sharpness of smooth_max (relative: applied to J / J_start)
  StructuredGain gain;
  std::optional<DampingRequirement> damping;  ///< one constraint ks_i <= 0 per plant
  /// @throws DimensionError / InputError on inconsistent plants, weights or gain structure.
  void check() const;
  int constraint_count() const { return damping ? static_cast<int>(plants.size()) : 0; }
};

/// Objective, constraints and their exact gradients at one parameter vector.
struct TuningEvaluation {
  bool stable = false;         ///< every plant's closed loop stable
  std::string unstable_plant;  ///< first unstable plant, with its largest real part
  double unstable_real = 0;
  double objective = 0;
  Eigen::VectorXd gradient;  ///< d objective / dp
  std::vector<double> plant_costs;
  Eigen::VectorXd constraints;  ///< ks_i (<= 0 feasible)
  Eigen::MatrixXd jacobian;     ///< constraints x parameters
};

/// @param scale objective is divided by it (the solvers pass the start cost so J ~ 1).
TuningEvaluation evaluate(const TuningProblem& problem, const Eigen::VectorXd& p,
                          bool gradients = true, double scale = 1.0);

}  // namespace ase::control
