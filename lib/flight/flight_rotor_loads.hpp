#pragma once
/// @file
/// The quasistatic rotor of the free-flight model: the period-averaged hub loads of the
/// converged periodic solution (rotor/trim.hpp, trim_periodic) of a RotorModel at the hub's
/// air velocity, with the uniform induced inflow from momentum theory (Glauert; Johnson,
/// Helicopter Theory, 1980, sec. 4.1.1)
///   lambda_i = C_T / (2 sqrt(mu^2 + (lambda_c + lambda_i)^2)),
/// mu the in-plane and lambda_c the axial (down through the disk) air speed over Omega R.
///
/// The air velocity enters the rotor model as its uniform gust inputs (hub axes), so any
/// direction of the in-plane flow is exact in the blade-element loads. The airframe's angular
/// velocity reaches the blades: about the shaft it adds to their inertial rotor speed; in the
/// disk plane (rigid blades) the shaft turns steadily under them (the tip-path plane lags the
/// shaft: the rotor part of the damping derivatives L_p and M_q), through the rotor model's
/// shaft-tilt kinematics with the shaft's motion prescribed. Not modelled: the in-plane rates
/// for elastic blades, the inflow gradients a turning rotor induces (uniform inflow only), and
/// the vortex-ring state (momentum theory does not hold in descent at rates near the induced
/// velocity).

#include <Eigen/Core>
#include <string>

#include "asekit/flight/flight_vehicle.hpp"
#include "asekit/rotor/trim.hpp"

namespace ase {

/// A converged (or not) quasistatic rotor solution.
struct FlightRotorLoads {
  bool converged = false;
  std::string message;                               ///< why not (rotor trim or inflow)
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< on the airframe, body axes, N
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< about the hub, body axes, N m
  double thrust = 0;                                 ///< N along the shaft (period average)
  double thrust_coefficient = 0;
  double torque = 0;          ///< aerodynamic torque required, N m (period average)
  double advance_ratio = 0;   ///< mu, in-plane air speed / (Omega R)
  double climb_inflow = 0;    ///< lambda_c, axial air speed down through the disk / (Omega R)
  double induced_inflow = 0;  ///< lambda_i, momentum theory
  Vector x0;                  ///< rotor state at psi = 0 (the next solution's start)
  int inflow_iterations = 0;
};

/// The loads of rotor `r` with rotor controls (theta0, theta1c, theta1s) (rad, the rotor's own
/// convention) when the air moves at `air_velocity` (m/s, body axes) relative to its hub and the
/// airframe turns at `angular_velocity` (rad/s, body axes).
/// `start` (optional) is a nearby solution to start from. Cost: a few periodic rotor trims (each
/// a Newton iteration on the shooting map over the rotor states, options.steps_per_rev RK4 steps
/// per period). Does not throw on a trim that does not converge: converged = false with the
/// message; throws InputError for rotor settings free flight does not take.
FlightRotorLoads flight_rotor_loads(const FlightRotor& r, const Eigen::Vector3d& air_velocity,
                                    const Eigen::Vector3d& angular_velocity,
                                    const Eigen::Vector3d& controls,
                                    const FlightRotorLoads* start = nullptr,
                                    const TrimOptions& options = {});

}  // namespace ase
