#pragma once
/// @file
/// The linear model of a model file at an operating point: what ase-linearize writes, as one
/// library call. An aeroelastic model (kind: aeroelastic) gives the aeroservoelastic plant at
/// the flight condition of the operating-point table (aeroelastic/flight_parameters.hpp); a
/// rotor model (kind: rotor) is trimmed and gives the periodic A(psi), B(psi), G(psi), C(psi),
/// D(psi) at the azimuth stations of the trim orbit (rotor/rotor_linearization.hpp), every
/// signal tagged with frame, blade and derivative order; a free-flight model (kind:
/// free_flight) is trimmed and gives the 6-DOF flight-dynamics StateSpace with the quasistatic
/// rotors (flight/flight_dynamics.hpp; `at`: speed, flight_path_angle, sideslip).

#include <filesystem>
#include <string>
#include <vector>

#include "asekit/io/model_file.hpp"

namespace ase {

struct ModelLinearizationOptions {
  /// Operating point, "V=137,altitude=3000" (aeroelastic) or "rotor_speed=30,theta0=0.1"
  /// (rotor overrides, rotor_file.hpp apply_override); empty: the file's.
  std::string at;
  int azimuths = 0;  ///< rotor: stations of the trim orbit (0: the file's)
  /// Rotor: central finite differences instead of AutoDiff; implied by a step below.
  bool finite_differences = false;
  double relative_step = 0.0;      ///< rotor: relative FD step (0: the default)
  std::string steps;               ///< rotor: absolute steps of named variables, "beta_1=1e-5"
  bool direct_deflection = false;  ///< aeroelastic: control surfaces take their deflection
  bool open_loop = false;          ///< aeroelastic: leave the file's control_loops open
};

struct ModelLinearization {
  AnyModel model;                     ///< StateSpace (aeroelastic) or PeriodicStateSpace (rotor)
  std::vector<std::string> warnings;  ///< e.g. airfoil tables left by the trim's angles
  std::string summary;                ///< one line: name, operating point, sizes
};

/// Linearizes the model file. Cost: an aeroelastic plant assembly (GAF fit evaluation, O(n^3)
/// in the modes) or a rotor trim plus one linearization per azimuth station.
/// @throws InputError when the file is neither kind (names both), for rotor-only options on an
/// aeroelastic file, bad `at` values (the table's message) or step texts; NumericalError when
/// the rotor trim does not converge (its message).
ModelLinearization linearize_model_file(const std::filesystem::path& path,
                                        const ModelLinearizationOptions& options);

}  // namespace ase
