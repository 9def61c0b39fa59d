#pragma once
// A light helicopter for the free-flight tests: a four-bladed articulated main rotor (zero hinge
// offset, no twist, no tip loss: the assumptions of the classical closed forms) above the c.g.
// and a two-bladed tail rotor pushing the tail to the right. Representative values, not a
// particular aircraft.

#include "asekit/flight/flight_vehicle.hpp"

namespace ase::test {

inline RotorParameters test_main_rotor() {
  RotorParameters p;
  p.num_blades = 4;
  p.radius = 5.0;
  p.chord = 0.3;
  p.blade_mass_per_length = 10.0;
  p.lift_slope = 5.73;
  p.rotor_speed = 40.0;
  p.quadrature_points = 6;
  return p;
}

inline RotorParameters test_tail_rotor() {
  RotorParameters p;
  p.num_blades = 2;
  p.radius = 1.0;
  p.chord = 0.18;
  p.blade_mass_per_length = 2.0;
  p.lift_slope = 5.73;
  p.rotor_speed = 200.0;
  p.quadrature_points = 6;
  return p;
}

/// Main rotor only (mixing: collective, longitudinal cyclic to theta1s, lateral to theta1c).
inline FlightVehicle test_single_rotor_vehicle() {
  FlightVehicle v;
  v.name = "test helicopter, main rotor only";
  v.airframe.name = "airframe";
  v.airframe.mass = 2000.0;
  v.airframe.inertia = Eigen::Vector3d(2000.0, 8000.0, 7000.0).asDiagonal();
  FlightRotor m;
  m.name = "main";
  m.rotor = test_main_rotor();
  m.hub = Eigen::Vector3d(0, 0, -1.5);
  v.rotors.push_back(m);
  v.mixing.gains = Matrix::Zero(3, 4);
  v.mixing.gains(0, 0) = 1;  // theta0 <- collective
  v.mixing.gains(2, 1) = 1;  // theta1s <- longitudinal cyclic
  v.mixing.gains(1, 2) = 1;  // theta1c <- lateral cyclic
  return v;
}

/// Main and tail rotor; pedal to the tail rotor's collective.
inline FlightVehicle test_helicopter() {
  FlightVehicle v = test_single_rotor_vehicle();
  v.name = "test helicopter";
  FlightRotor t;
  t.name = "tail";
  t.rotor = test_tail_rotor();
  t.hub = Eigen::Vector3d(-6.0, 0, 0);
  t.shaft = Eigen::Vector3d(0, 1, 0);
  v.rotors.push_back(t);
  Matrix g = Matrix::Zero(6, 4);
  g.topRows(3) = v.mixing.gains;
  g(3, 3) = 1;  // tail theta0 <- pedal
  v.mixing.gains = g;
  return v;
}

}  // namespace ase::test
