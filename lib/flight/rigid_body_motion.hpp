#pragma once
/// @file
/// Six-DOF rigid-body equations of the airframe in body axes (flight_vehicle.hpp), the state
/// x = (u, v, w, p, q, r, phi, theta, psi) (m/s, rad/s, rad):
///   m (V' + omega x V) = F + m g_b,  g_b = g (-sin theta, sin phi cos theta, cos phi cos theta),
///   I omega' + omega x (I omega) = M,
///   phi' = p + (q sin phi + r cos phi) tan theta,  theta' = q cos phi - r sin phi,
///   psi' = (q sin phi + r cos phi) / cos theta,
/// F, M the applied (non-gravitational) force and moment about the c.g., body axes
/// (Etkin, Dynamics of Atmospheric Flight, 1972, ch. 5).

#include <Eigen/Core>

#include "asekit/structure/assembly.hpp"

namespace ase {

using FlightState = Eigen::Matrix<double, 9, 1>;  ///< u, v, w, p, q, r, phi, theta, psi
using BodyLoads = Eigen::Matrix<double, 6, 1>;    ///< X, Y, Z (N), L, M, N (N m)

/// x' of the rigid body under `loads` and gravity g. Pre-condition: a validated airframe
/// (FlightVehicle::validate) and |theta| < pi/2 (the Euler angles are singular there). Cost O(1).
FlightState rigid_body_rates(const RigidBody& body, double g, const FlightState& x,
                             const BodyLoads& loads);

/// Exact Jacobians of rigid_body_rates: A = dx'/dx at fixed loads (inertia, gravity and the
/// velocity cross-product terms), B = dx'/dloads (9 x 6).
struct RigidBodyJacobian {
  Eigen::Matrix<double, 9, 9> A;
  Eigen::Matrix<double, 9, 6> B;
};
RigidBodyJacobian rigid_body_jacobian(const RigidBody& body, double g, const FlightState& x);

/// The load the weight puts on the body, m g_b (force) and no moment about the c.g.
BodyLoads gravity_loads(const RigidBody& body, double g, double phi, double theta);

}  // namespace ase
