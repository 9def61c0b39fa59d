#pragma once
/// @file
/// H2 cost of a static output-feedback loop and its exact gradient (adjoint Lyapunov equation).
///
/// Plant x' = A x + B u + G w, measured y = C x, performance z = Cz x + Dz u, white noise w with
/// intensity W (E[w(t) w(s)^T] = W delta(t-s)); a gust-shaped disturbance is handled by
/// augmenting the plant with its shaping filter first (analysis/gust_plant.hpp), so w stays white.
/// With u = K y the closed loop is
///   A_cl = A + B K C,   C_cl = Cz + Dz K C,
/// and the cost is the weighted steady-state output variance
///   J = trace(Wz C_cl P C_cl^T),   A_cl P + P A_cl^T + G W G^T = 0.
/// Gradient (derivation in docs/control.md): with the adjoint L of
///   A_cl^T L + L A_cl + C_cl^T Wz C_cl = 0,
///   dJ/dK = 2 (B^T L + Dz^T Wz C_cl) P C^T.
/// Two Lyapunov solves per cost-plus-gradient evaluation.

#include "asekit/control/structured_gain.hpp"

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ase {

/// One plant (flight condition) of an H2 tuning problem. Sizes: A nx x nx, B nx x nu,
/// C ny x nx, G nx x nw, W nw x nw (symmetric >= 0), Cz nz x nx, Dz nz x nu, Wz nz x nz
/// (symmetric >= 0, usually diagonal weights 1/z_max^2).
struct H2Plant {
  std::string name;
  Eigen::MatrixXd A, B, C, G, W, Cz, Dz, Wz;
  /// Outputs with an RMS limit r = Cr x + Dr u (nr x nx, nr x nu; may be empty): constraint
  /// rms_i <= rms_limits(i) (same unit as r_i) for this plant.
  Eigen::MatrixXd Cr, Dr;
  Eigen::VectorXd rms_limits;
  std::vector<std::string> rms_names;
  /// @throws DimensionError naming the first matrix whose size disagrees.
  void check() const;
};

/// LQ problem J = E int x^T Q x + u^T R u dt from x(0) with covariance X0 (white-noise form:
/// G W G^T = X0), full-state feedback u = K x: C = I, Cz = [I; 0], Dz = [0; I], Wz = diag(Q, R).
/// Its minimum over K is the LQR gain K = -R^-1 B^T X for any X0 > 0.
H2Plant lq_plant(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                 const Eigen::MatrixXd& R, const Eigen::MatrixXd& X0);

struct H2Evaluation {
  double J = 0;           ///< cost (infinite when A_cl is not stable)
  bool stable = false;    ///< all eigenvalues of A_cl in the open left half plane
  double max_real = 0;    ///< largest real part of the closed-loop eigenvalues
  Eigen::MatrixXd dJ_dK;  ///< nu x ny gradient (only when requested and stable)
  Eigen::MatrixXd P;      ///< closed-loop state covariance
};

/// Cost (and, with `gradient`, dJ/dK) at gain K.
/// @throws DimensionError when K is not nu x ny.
H2Evaluation evaluate_h2(const H2Plant& plant, const Eigen::MatrixXd& K, bool gradient = true);

/// RMS limits of one plant at gain K, as smooth constraints
///   g_i = (c_i P c_i^T) / limit_i^2 - 1 <= 0,   c_i = Cr_i + Dr_i K C,
/// with P the closed-loop covariance from evaluate_h2. Gradient by one adjoint Lyapunov equation
/// per limit: A_cl^T L_i + L_i A_cl + c_i^T c_i = 0, dg_i/dK = 2 (B^T L_i + Dr_i^T c_i) P C^T /
/// limit_i^2.
struct RmsEvaluation {
  Eigen::VectorXd rms;                 ///< RMS of each limited output
  Eigen::VectorXd g;                   ///< constraint values
  std::vector<Eigen::MatrixXd> dg_dK;  ///< nu x ny each (when requested)
};

/// @throws DimensionError when K or P has the wrong size; InputError for a limit <= 0.
RmsEvaluation evaluate_rms_limits(const H2Plant& plant, const Eigen::MatrixXd& K,
                                  const Eigen::MatrixXd& P, bool gradient = true);

}  // namespace ase
