#pragma once
/// @file
/// Longitudinal and lateral-directional subsets of the 6-DOF flight-dynamics model
/// (flight_dynamics.hpp) of an aircraft symmetric about its x-z plane, where the two motions do
/// not couple: longitudinal states u, w, q, theta with the controls collective and
/// longitudinal_cyclic; lateral-directional states v, p, r, phi, psi with lateral_cyclic and
/// pedal. A single main rotor is not symmetric (its rotation and the tail rotor couple the
/// motions); coaxial or side-by-side counter-rotating rotors with mirrored mixing can be.

#include "asekit/core/state_space.hpp"

namespace ase {

struct FlightDynamicsSubsets {
  StateSpace longitudinal, lateral;
  /// Largest cross-coupling entry of A and B relative to the largest entry of its row.
  double coupling = 0;
};

/// Splits `full` (the 9-state, 4-control model of flight_dynamics_model()). Cost O(n^2).
/// @throws InputError when the model is not that model (names the missing signal) or when the
/// coupling exceeds `tolerance`, naming the largest coupling entry (e.g. "A(u, p)"), its value
/// and its row's largest entry.
FlightDynamicsSubsets longitudinal_lateral(const StateSpace& full, double tolerance = 1e-3);

}  // namespace ase
