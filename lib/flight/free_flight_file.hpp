#pragma once
/// @file
/// Free-flight model files (YAML or JSON, `kind: free_flight`; docs/free-flight.md, "Model
/// file"), read with the one structured-file reader (io/document.hpp): the airframe, the rotors
/// (each a rotor model file, `kind: rotor`, whose rotor block is used; its operating point,
/// controls and trim settings are not), the pilot mixing, the flight condition and the trim
/// settings. Errors give file, line, column and key.

#include <filesystem>
#include <string>

#include "asekit/core/result_table.hpp"
#include "asekit/flight/flight_dynamics.hpp"

namespace ase {

struct FreeFlightSpec {
  std::string name;
  FlightVehicle vehicle;
  FlightTrimSpec trim;
  std::filesystem::path source;
};

/// Reads a free-flight model file. Cost: the file and each rotor file parsed once.
/// @throws InputError naming the file, line and key (unknown keys, a rotor name that is not an
/// identifier or is repeated, a rotation direction other than +1 or -1, a mixing matrix of the
/// wrong size, an inertia that is not positive definite, unknown trim names, more targets than
/// variables).
FreeFlightSpec read_free_flight_spec(const std::filesystem::path& path);

/// True when the YAML or JSON file declares `kind: free_flight` (false for other kinds and for
/// files that cannot be read).
bool is_free_flight_file(const std::filesystem::path& path);

/// Applies a `name=value` override of the flight condition: speed (m/s), flight_path_angle,
/// sideslip (rad), turn_rate (rad/s). @throws InputError listing these for another name.
void apply_free_flight_override(FreeFlightSpec& spec, const std::string& name, double value);

/// The trim report as result tables (what ase-trim writes for a free-flight file):
/// - `summary`: quantity, value, unit: speed, flight_path_angle, sideslip, turn_rate, pitch,
///   roll, u, v, w, iterations;
/// - `controls`: control, value, unit: the pilot controls, then each rotor's theta0, theta1c,
///   theta1s (`main_theta0`);
/// - `rotors`: rotor, thrust, torque, advance_ratio, climb_inflow, induced_inflow, force_x/y/z,
///   moment_x/y/z (body axes, about the c.g.);
/// - `residuals`: target, value, unit (X..N: m V' and I omega' at the trim);
/// - `history`: iteration, residual (largest scaled target residual);
/// - `derivatives` when `derivatives` is given (flight_dynamics.hpp derivative_table()).
/// Metadata: model, converged, message when not converged. Cost O(rotors + iterations).
ResultDocument free_flight_trim_report(const FreeFlightSpec& spec, const FreeFlightModel& model,
                                       const FlightTrim& trim,
                                       const StabilityDerivatives* derivatives = nullptr);

}  // namespace ase
