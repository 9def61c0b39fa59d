#pragma once
/// @file
/// Free-flight trim (docs/free-flight.md): the pilot controls and the pitch and roll attitudes
/// that bring the aircraft to steady flight (hover, level flight, climb or descent at a
/// flight-path angle, and a steady turn at a turn rate), with the periodic rotor solutions
/// nested inside (flight_rotor_loads.hpp).
///
/// The flight state follows from the condition and the attitudes: with heading psi, pitch
/// theta, roll phi and sideslip beta, the body velocity is V (cos alpha cos beta, sin beta,
/// sin alpha cos beta) with the angle of attack alpha that gives the climb rate V sin(gamma) in
/// earth axes; the body rates are those of a turn at the rate Omega about the earth vertical,
/// (p, q, r) = Omega (-sin theta, sin phi cos theta, cos phi cos theta) (zero without a turn).
/// The equilibrium is steady motion: the body-axis accelerations vanish, so the force residual
/// is m V' = F + m g_b - m omega x V and the moment residual I omega' = M - omega x I omega.

#include <string>
#include <vector>

#include "asekit/flight/free_flight_model.hpp"

namespace ase {

struct FreeFlightCondition {
  double speed = 0;              ///< V, m/s (>= 0), relative to the still air
  double flight_path_angle = 0;  ///< gamma, rad, climb positive, |gamma| < pi/2
  double sideslip = 0;           ///< beta, rad, wind from the right positive
  double heading = 0;            ///< psi, rad (has no effect on the equilibrium)
  double turn_rate = 0;          ///< Omega, rad/s about the earth vertical, right turn positive
};

struct FlightTrimSpec {
  FreeFlightCondition condition;
  /// Unknowns, from collective, longitudinal_cyclic, lateral_cyclic, pedal, pitch, roll; the
  /// others stay at their start values.
  std::vector<std::string> variables = {
      "collective", "longitudinal_cyclic", "lateral_cyclic", "pedal", "pitch", "roll"};
  /// Equilibrium equations to meet, from X, Y, Z (force with the weight and the inertial
  /// terms, N), L, M, N (moment about the c.g., N m); at most as many as variables.
  std::vector<std::string> targets = {"X", "Y", "Z", "L", "M", "N"};
  PilotControls pilot_start = PilotControls::Zero();  ///< rad
  double pitch_start = 0, roll_start = 0;             ///< rad
  int max_iterations = 30;
  /// Convergence: every target residual below tolerance times its scale (forces: the weight;
  /// moments: the weight times the first rotor's radius).
  double tolerance = 1e-7;
  double step = 1e-4;  ///< rad, central-difference step of the Newton Jacobian
};

struct FlightTrimIteration {
  int iteration = 0;
  double residual = 0;  ///< largest scaled target residual
};

struct FlightTrim {
  bool converged = false;
  /// Without convergence: the target with the largest remaining residual, its value and unit and
  /// its size relative to its scale (or the rotor that did not converge).
  std::string message;
  FreeFlightCondition condition;
  FlightState state = FlightState::Zero();
  PilotControls pilot = PilotControls::Zero();
  FlightLoads loads;                       ///< rotor loads at the trim
  BodyLoads residual = BodyLoads::Zero();  ///< X..N with the weight at the trim
  std::vector<std::string> variables, targets;
  std::vector<FlightTrimIteration> history;
};

/// Body velocity (u, v, w) in the flight condition at attitudes phi, theta. Throws InputError
/// when the climb rate cannot be reached at these attitudes and sideslip.
Eigen::Vector3d flight_velocity(const FreeFlightCondition& c, double phi, double theta);

/// Trims the aircraft. Newton's method with a central-difference Jacobian (2 load evaluations
/// per variable per iteration) and a minimum-norm step when there are fewer targets than
/// variables, halved while the residual grows. Throws InputError for unknown variable or target
/// names, repeated names, more targets than variables, a negative speed, |gamma| >= pi/2 or a
/// turn rate with zero speed.
/// A trim that does not converge returns converged = false with the message.
FlightTrim trim_free_flight(const FreeFlightModel& model, const FlightTrimSpec& spec);

}  // namespace ase
