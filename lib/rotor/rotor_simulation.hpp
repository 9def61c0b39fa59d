#pragma once
/// @file
/// Nonlinear time simulation of a rotor model (what ase-simulate runs): the model's equations
/// (rotor_model.hpp) integrated by the adaptive Dormand-Prince method (core/ode.hpp) from the
/// trimmed periodic orbit (trim_rotor) or from rest, with steps in the controls and the
/// disturbances at t = 0. It checks a linearization against the nonlinear model and runs
/// simple manoeuvres.

#include <string>
#include <utility>
#include <vector>

#include "asekit/core/result_table.hpp"
#include "asekit/rotor/rotor_file.hpp"

namespace ase {

struct RotorSimulationOptions {
  double duration = 0.0;     ///< simulated time, s (> 0)
  double output_step = 0.0;  ///< output interval, s; 0: 1/72 of a revolution
  /// Steps added at t = 0: a control input (added to the trim controls) or a disturbance,
  /// by name (theta0, w_gust, ...).
  std::vector<std::pair<std::string, double>> steps;
  bool from_trim = true;  ///< start on the trimmed orbit; false: zero states, the file's controls
};

struct RotorSimulation {
  /// Table `history`: time (s), then every state, then every output (names and units of the
  /// model's signals), one row per output time.
  ResultTable history;
  int steps_accepted = 0;  ///< integrator steps
};

/// Simulates `spec` (its operating point already applied).
/// Cost: the adaptive integration, O(steps x model evaluation).
/// @throws InputError for a non-positive duration or output step; SignalError for a step name
/// that is neither an input nor a disturbance (lists both); NumericalError when the trim does
/// not converge (the trim's message) or the integration fails.
RotorSimulation simulate_rotor(const RotorSpec& spec, const RotorSimulationOptions& options);

}  // namespace ase
