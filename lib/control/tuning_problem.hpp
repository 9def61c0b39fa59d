#pragma once
/// @file
/// A gain-tuning problem over several plants (flight conditions): one structured static gain
/// plus fixed-structure dynamic elements (controller_element.hpp), the weighted H2 costs of the
/// plants combined by a sum or a smooth max, and per-plant constraints: damping (KS envelope,
/// damping_constraint.hpp) and RMS limits (h2_cost.hpp). Solvers: tuning_solvers.hpp.

#include "asekit/control/controller_element.hpp"
#include "asekit/control/damping_constraint.hpp"
#include "asekit/control/h2_cost.hpp"
#include "asekit/control/structured_gain.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ase {

enum class Aggregate {
  sum,         ///< J = sum_i w_i J_i
  smooth_max,  ///< J = KS_rho(w_i J_i) = max + log(sum exp(rho (w_i J_i - max)))/rho
};

struct TuningProblem {
  std::vector<H2Plant> plants;  ///< all share nu (inputs) and ny (measurements)
  std::vector<double> weights;  ///< one per plant (empty = all 1); 0 = constraints only
  Aggregate aggregate = Aggregate::sum;
  double max_rho = 20;  ///< KS sharpness of smooth_max (relative: applied to J / J_start)
  StructuredGain gain;  ///< static part u = K y (nu x ny)
  std::vector<ControllerElement> elements;    ///< dynamic elements added to the static loop
  std::optional<DampingRequirement> damping;  ///< one constraint ks_i <= 0 per plant
  /// @throws DimensionError / InputError on inconsistent plants, weights or gain structure.
  void check() const;
  /// Per plant: the damping constraint (if any), then its RMS limits.
  int constraint_count() const;
  /// "PLANT: damping" / "PLANT: rms NAME" in the order of TuningEvaluation::constraints.
  std::vector<std::string> constraint_names() const;
  ControllerStructure controller() const { return {gain, elements}; }
  /// Parameter vector [free static entries; free element parameters] and its bounds.
  Eigen::VectorXd parameters() const { return controller().parameters(); }
  Eigen::VectorXd lower_bounds() const { return controller().lower_bounds(); }
  Eigen::VectorXd upper_bounds() const { return controller().upper_bounds(); }
  int parameter_count() const { return controller().parameter_count(); }
};

/// Objective, constraints and their exact gradients at one parameter vector.
struct TuningEvaluation {
  bool stable = false;         ///< every plant's closed loop stable
  std::string unstable_plant;  ///< first unstable plant, with its largest real part
  double unstable_real = 0;
  double objective = 0;
  Eigen::VectorXd gradient;  ///< d objective / dp
  std::vector<double> plant_costs;
  Eigen::VectorXd constraints;  ///< constraint_names() order (<= 0 feasible)
  Eigen::MatrixXd jacobian;     ///< constraints x parameters
};

/// @param p parameter vector (TuningProblem::parameters() layout).
/// @param scale objective is divided by it (the solvers pass the start cost so J ~ 1).
TuningEvaluation evaluate(const TuningProblem& problem, const Eigen::VectorXd& p,
                          bool gradients = true, double scale = 1.0);

}  // namespace ase
