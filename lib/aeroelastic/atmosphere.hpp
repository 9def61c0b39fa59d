#pragma once
/// @file
/// ICAO / ISO 2533 standard atmosphere (troposphere and lower stratosphere, 0..20 km geopotential)
/// and flight conditions from (V, rho) or (Mach, altitude).

#include <string>

namespace ase {

/// Standard-atmosphere state at one altitude (SI).
struct AtmosphereState {
  double temperature = 0.0;     ///< K
  double pressure = 0.0;        ///< Pa
  double density = 0.0;         ///< kg/m^3
  double speed_of_sound = 0.0;  ///< m/s
};

/// ISA at geopotential altitude h (m), -500 <= h <= 20000:
/// T = 288.15 - 0.0065 h (h <= 11000, then 216.65), p = 101325 (T/288.15)^(g0/(0.0065 R)) below
/// 11 km and p11 exp(-g0 (h - 11000)/(R T11)) above; rho = p/(R T), a = sqrt(1.4 R T),
/// R = 287.05287 J/(kg K), g0 = 9.80665 m/s^2.
/// @throws InputError outside the range.
AtmosphereState standard_atmosphere(double altitude_m);

inline constexpr double feet_to_metres = 0.3048;
inline constexpr double slug_per_ft3_to_kg_per_m3 = 515.378818;

/// A flight condition: true airspeed V (m/s), density rho (kg/m^3), Mach; altitude (m) when it
/// came from the atmosphere (otherwise NaN-free 0 with has_altitude false).
struct FlightCondition {
  double velocity = 0.0;
  double density = 0.0;
  double mach = 0.0;
  double altitude = 0.0;
  bool has_altitude = false;

  double dynamic_pressure() const { return 0.5 * density * velocity * velocity; }
  /// V and rho given (Mach as given, default 0: incompressible strip theory).
  /// @throws InputError for V <= 0 or rho <= 0 or non-finite values.
  static FlightCondition from_velocity_density(double velocity, double density, double mach = 0.0);
  /// Mach and altitude (m) with the ISA: V = Mach a(h), rho = rho(h).
  static FlightCondition from_mach_altitude(double mach, double altitude_m);
};

}  // namespace ase
