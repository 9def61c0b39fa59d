#pragma once
/// @file
/// The report of a rotor trim (what ase-trim writes) as result tables (core/result_table.hpp):
/// - `summary`: quantity, value, unit: inflow_ratio (the period-averaged total mean inflow; a
///   wind turbine reports axial_induction instead), shaft_angle (rad, helicopter rotors),
///   newton_iterations, inflow_iterations;
/// - `controls`: input, value, unit: every control input at the trim (with the rotor-speed DOF
///   also the balancing torque);
/// - `trim_variables`: variable, value: the unknowns the trim solved for;
/// - `targets`: output, value, target, residual: the period-averaged targets met;
/// - `harmonics`: state, mean, cos1, sin1, ..., cosN, sinN: of every displacement DOF (and the
///   Pitt-Peters inflow states) over the trimmed orbit;
/// - `history`: iteration, periodicity, targets: the residuals of the Newton iterations.
/// Metadata: model, converged (true | false), message when not converged.

#include "asekit/core/result_table.hpp"
#include "asekit/rotor/rotor_file.hpp"

namespace ase {

/// The report of `trim` (trim_rotor() of `spec`), with `harmonics` harmonics per state
/// (0..20). Cost: one output evaluation per orbit sample and one Fourier fit per state.
/// @throws InputError for a harmonics count outside 0..20.
ResultDocument trim_report(const RotorSpec& spec, const RotorTrim& trim, int harmonics = 2);

}  // namespace ase
