#pragma once
/// @file
/// Closed-loop damping and decay-rate constraints with eigenvalue-sensitivity gradients.
///
/// For every closed-loop eigenvalue lambda = sigma + i omega of A_cl = A + B K C with
/// omega >= 0 and omega in [omega_min, omega_max] (rad/s) the requirements are
///   g_zeta  = zeta_min - zeta <= 0,   zeta = -sigma / |lambda|,
///   g_alpha = sigma + alpha   <= 0.
/// The max over the modes in the band is not differentiable where two modes swap; it is
/// replaced by the Kreisselmeier-Steinhauser (log-sum-exp) envelope
///   KS(g) = g_max + (1/rho) log sum_k exp(rho (g_k - g_max)),
/// which is smooth, never below max g_k and at most log(m)/rho above it (m modes).
/// Eigenvalue sensitivity (simple eigenvalue, right v, left w): d lambda = w^H (B dK C) v / (w^H
/// v), so d lambda / dK = conj(B^T w) (C v)^T / conj(w^H v) entrywise as in docs/control.md.

#include "asekit/control/h2_cost.hpp"

#include <Eigen/Dense>

namespace ase {

struct DampingRequirement {
  double zeta_min = 0;   ///< minimum damping ratio (set < -1 to disable)
  double alpha = 0;      ///< required decay: Re(lambda) <= -alpha (set -inf to disable)
  double omega_min = 0;  ///< band of |Im(lambda)|, rad/s
  double omega_max = 1e300;
  double rho = 50;  ///< KS sharpness
  bool use_zeta = true;
  bool use_alpha = true;
};

struct DampingEvaluation {
  double ks = 0;           ///< smooth envelope (<= 0 means satisfied, up to log(m)/rho)
  double worst = 0;        ///< exact max of the g_k
  double min_zeta = 0;     ///< smallest damping ratio in the band
  double max_real = 0;     ///< largest real part in the band
  int modes = 0;           ///< number of modes in the band
  Eigen::MatrixXd dks_dK;  ///< nu x ny gradient of ks
};

/// @throws DimensionError when K is not nu x ny; NumericalError when no mode lies in the band.
DampingEvaluation evaluate_damping(const H2Plant& plant, const Eigen::MatrixXd& K,
                                   const DampingRequirement& req);

}  // namespace ase
