#pragma once
/// @file
/// The flutter sweep of ase-flutter as one library call (the tool and the Python package call
/// it): an aeroelastic model file, a swept flight-condition parameter and the fixed ones, p-k on
/// the tabulated GAFs or the eigenvalue sweep of the rational model, the points and crossings
/// tables of flutter_result.hpp.

#include <functional>
#include <string>

#include "asekit/aeroelastic/flutter_result.hpp"
#include "asekit/core/result_table.hpp"

namespace ase {

/// What ase-flutter's options say.
struct FlutterRun {
  std::string model;          ///< aeroelastic model file (kind: aeroelastic)
  std::string sweep;          ///< "velocity=START:STEP:STOP" (V, density/rho, altitude)
  std::string at;             ///< fixed flight-condition values ("altitude=3000", "Mach=0.5")
  std::string method = "pk";  ///< pk or ss
  std::string interpolation;  ///< p-k GAF interpolation in k: "" (spline), spline or linear
  double density = -1.0;      ///< > 0: the same as `at` rho=...
  /// Called between the steps of the sweep (each p-k branch solve, each state matrix of the
  /// ss sweep; may be empty); it may throw Cancelled (core/cancellation.hpp) to stop it.
  std::function<void()> checkpoint;
};

struct FlutterRunResult {
  FlutterSweep sweep;
  /// tool ase-flutter; metadata method, parameter and (one density over the velocity sweep)
  /// density; tables points and crossings (flutter_tables).
  ResultDocument document;
};

/// Runs the sweep. The swept parameter and the fixed ones combine by the rules of
/// flight_parameters.hpp at every value.
/// @throws InputError for a bad sweep text, a parameter other than velocity, density or
///   altitude, a density given twice, `interpolation` with method ss, a bad model file or a
///   flight condition the model cannot take (checked at the first and last value before the
///   sweep). Cost: one p-k iteration (or one eigenvalue problem) per value and branch.
FlutterRunResult run_flutter(const FlutterRun& run);

}  // namespace ase
