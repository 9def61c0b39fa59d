#pragma once
/// @file
/// The helicopter in free flight (docs/free-flight.md): one airframe rigid body carrying N rotors,
/// and the pilot's controls mixed to the rotors' swashplates (CAMRAD's control-system mixing).
///
/// Axes and signs:
/// - Body axes: x forward, y right, z down, origin at the aircraft c.g.; positions (the c.g. and
///   the hubs) are given in one reference frame parallel to the body axes.
/// - Euler angles phi (roll), theta (pitch), psi (heading) in the 3-2-1 order, from earth axes
///   (x north, y east, z down) to body axes.
/// - A rotor's hub axes (rotor_model.hpp: x the azimuth origin, y, z along the shaft toward the
///   thrust) are placed in body axes by FlightRotor::shaft and ::azimuth_origin. The rotor model
///   turns counter-clockwise about its z; a rotor with direction -1 is the mirror image of one
///   with +1 in the plane of shaft and azimuth origin (rotor_frame()).
///
/// The airframe body is the whole aircraft (blades included): the rotors add period-averaged hub
/// loads only (the quasistatic rotor; flight_rotor_loads.hpp).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "asekit/core/state_space.hpp"
#include "asekit/rotor/rotor_model.hpp"
#include "asekit/structure/assembly.hpp"

namespace ase {

/// One rotor on the airframe.
struct FlightRotor {
  std::string name;
  /// Rigid or elastic blades, helicopter mode. The operating condition (advance_ratio,
  /// inflow_ratio, shaft_angle) is set by the flight state and ignored here; no wind-turbine
  /// mode, dynamic inflow, hub, shaft-tilt or rotor-speed DOF (those belong to a coupled model).
  RotorParameters rotor;
  Eigen::Vector3d hub = Eigen::Vector3d::Zero();  ///< m, hub centre, reference frame
  /// Unit vector along the shaft toward the thrust (hub z), body axes: (0, 0, -1) for an upright
  /// main rotor, (0, 1, 0) for a tail rotor pushing the tail to the right.
  Eigen::Vector3d shaft = Eigen::Vector3d(0, 0, -1);
  /// Azimuth origin (hub x, where blade 1 is at psi = 0), body axes; projected onto the disk
  /// plane. Default aft, rotor_model.hpp's downstream direction in forward flight.
  Eigen::Vector3d azimuth_origin = Eigen::Vector3d(-1, 0, 0);
  /// +1: counter-clockwise about the shaft (right hand about the thrust direction; seen from
  /// above for an upright main rotor); -1: clockwise. Nothing else.
  int direction = 1;
};

/// Pilot controls to rotor controls: rotor = offsets + gains * pilot, where rotor stacks
/// (theta0, theta1c, theta1s) of every rotor in order, in that rotor's own azimuth convention
/// (rad), and pilot = (collective, longitudinal_cyclic, lateral_cyclic, pedal) (rad).
struct PilotMixing {
  Matrix gains;    ///< 3 N x 4
  Vector offsets;  ///< 3 N (empty: zeros)
};

struct FlightVehicle {
  std::string name;
  /// Mass (kg, > 0), c.g. (reference frame, m) and inertia about the c.g. in body axes (kg m^2,
  /// symmetric positive definite; I_xz enters with its sign as an off-diagonal entry).
  RigidBody airframe;
  std::vector<FlightRotor> rotors;
  PilotMixing mixing;
  double gravity = 9.80665;  ///< m/s^2

  /// Throws InputError naming the field and the value found: mass not positive, inertia not
  /// symmetric positive definite, no rotor, a direction other than +1 or -1, a shaft or azimuth
  /// origin that is zero or parallel to the shaft, a rotor setting free flight does not take, a
  /// mixing matrix or offset vector of the wrong size.
  void validate() const;
};

/// Names and units of the pilot controls: collective, longitudinal_cyclic, lateral_cyclic,
/// pedal (rad).
const SignalList& pilot_control_signals();

/// The rotor model's hub axes in body axes: columns x (azimuth origin), y, z (shaft), with y
/// = direction * (z x x). For direction -1 the frame is a reflection: vectors map as v_body = E
/// v_rotor, moments (axial vectors) as M_body = det(E) E M_rotor. Cost O(1). Throws InputError
/// for a zero shaft or an azimuth origin parallel to it.
Eigen::Matrix3d rotor_frame(const FlightRotor& r);

}  // namespace ase
