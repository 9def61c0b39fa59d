#pragma once
/// @file
/// The flight-dynamics model with the quasistatic rotor (docs/free-flight.md): stability and
/// control derivatives by central differences of converged rotor solutions about a free-flight
/// trim, and the linear 6-DOF model
///   x' = A x + B u,  x = (u, v, w, p, q, r, phi, theta, psi),  u = pilot controls,
/// A = J_x + J_F [D_x 0],  B = J_F D_c, with J_x, J_F the rigid-body Jacobians
/// (rigid_body_motion.hpp: inertia, gravity and velocity cross-product terms at the trim) and
/// D_x, D_c the derivatives. Perturbations are about the trim values.

#include <vector>

#include "asekit/core/result_table.hpp"
#include "asekit/flight/flight_trim.hpp"

namespace ase {

struct DerivativeSteps {
  double velocity = 0.1;  ///< m/s, for u, v, w
  double rate = 0.01;     ///< rad/s, for p, q, r
  double control = 1e-3;  ///< rad, for the pilot controls
};

/// Dimensional derivatives: rows X, Y, Z (N), L, M, N (N m, about the c.g., body axes); columns
/// u, v, w (per m/s), p, q, r (per rad/s) and collective, longitudinal_cyclic, lateral_cyclic,
/// pedal (per rad). Gravity is not in them (it is in the state matrix).
struct StabilityDerivatives {
  Eigen::Matrix<double, 6, 6> state;                       ///< d(X..N)/d(u..r)
  Eigen::Matrix<double, 6, 4> control;                     ///< d(X..N)/d(pilot controls)
  std::vector<Eigen::Matrix<double, 6, 6>> rotor_state;    ///< each rotor's share
  std::vector<Eigen::Matrix<double, 6, 4>> rotor_control;  ///< each rotor's share
  /// Each rotor's aerodynamic torque Q (N m, period average) per column: u..r, then the pilot
  /// controls (one row per rotor, 10 columns).
  Matrix rotor_torque;
};

/// Derivatives about a converged trim. Cost: 20 load evaluations (2 per column), each one
/// quasistatic solution per rotor started from the trim's. Throws NumericalError naming the
/// column when a perturbed rotor solution does not converge, InputError for a trim that did not
/// converge.
StabilityDerivatives stability_derivatives(const FreeFlightModel& model, const FlightTrim& trim,
                                           const DerivativeSteps& steps = {});

/// The 6-DOF state-space model (outputs = states) with signal names and units and the trim's
/// operating point: speed, flight_path_angle, sideslip, pitch, roll, the pilot controls, the
/// mass and per rotor NAME_rotor_speed, NAME_rho, NAME_thrust, NAME_torque, NAME_advance_ratio,
/// NAME_induced_inflow. Cost O(1).
StateSpace flight_dynamics_model(const FreeFlightModel& model, const FlightTrim& trim,
                                 const StabilityDerivatives& d);

/// The derivative table `derivatives` in long form, columns component (`total` or a rotor's
/// name), force (X..N, and Q for a rotor's torque), variable (u..r, the pilot controls), value,
/// unit (e.g. N/(m/s), N*m/(rad/s)): 60 rows for the total, 70 per rotor. Cost O(rows).
ResultTable derivative_table(const FreeFlightModel& model, const StabilityDerivatives& d);

}  // namespace ase
