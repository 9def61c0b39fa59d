#pragma once
/// @file
/// The free-flight model: airframe rigid body (rigid_body_motion.hpp), gravity and the
/// quasistatic rotors (flight_rotor_loads.hpp) with the pilot controls mixed to the rotors
/// (flight_vehicle.hpp). Still air; no airframe aerodynamics yet (docs/free-flight.md).

#include <vector>

#include "asekit/flight/flight_rotor_loads.hpp"
#include "asekit/flight/flight_vehicle.hpp"
#include "asekit/flight/rigid_body_motion.hpp"

namespace ase {

using PilotControls = Eigen::Matrix<double, 4, 1>;  ///< collective, long., lat. cyclic, pedal

/// Applied loads at one flight state (gravity excluded).
struct FlightLoads {
  bool converged = false;
  std::string message;                  ///< the first rotor that did not converge, and why
  BodyLoads total = BodyLoads::Zero();  ///< X, Y, Z, L, M, N about the c.g., body axes
  std::vector<BodyLoads> per_rotor;     ///< each rotor's share of `total`
  std::vector<FlightRotorLoads> rotors;
};

class FreeFlightModel {
 public:
  /// Validates the vehicle (FlightVehicle::validate throws InputError).
  explicit FreeFlightModel(FlightVehicle v, TrimOptions rotor_trim = default_rotor_trim());

  const FlightVehicle& vehicle() const { return v_; }
  const TrimOptions& rotor_trim_options() const { return rotor_trim_; }

  /// Rotor controls (3 per rotor, rotor order) of the pilot controls: offsets + gains * pilot.
  Vector rotor_controls(const PilotControls& pilot) const;

  /// The rotors' loads at state x (only u..r matter) and the pilot controls. Each rotor starts
  /// from `start` when given (a nearby solution, same rotor order). Cost: one quasistatic rotor
  /// solution per rotor. Thread-safe (no state is kept).
  FlightLoads loads(const FlightState& x, const PilotControls& pilot,
                    const FlightLoads* start = nullptr) const;

  /// x' at x with the loads `l` (from loads()). Cost O(1).
  FlightState rates(const FlightState& x, const FlightLoads& l) const;

  /// Rotor trim settings for the quasistatic solutions: 72 RK4 steps per period and 36 averaging
  /// stations (the periodic flap response to 0.1 % and better).
  static TrimOptions default_rotor_trim();

 private:
  FlightVehicle v_;
  TrimOptions rotor_trim_;
};

}  // namespace ase
