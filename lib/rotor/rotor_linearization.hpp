#pragma once
/// @file
/// Periodic linearization of a trimmed rotor at the model file's azimuth stations, checked for
/// aliasing: what ase-linearize and the rotor re-linearizer (operating-point sweeps) both do.

#include "asekit/core/linearize.hpp"
#include "asekit/core/periodic_state_space.hpp"
#include "asekit/rotor/rotor_file.hpp"

namespace ase {

/// Sets the trim to return its orbit at the spec's `azimuths` stations and at the midpoints
/// between them (trim_options.azimuth_stations = 2 azimuths, steps_per_rev rounded up to a
/// multiple of it). Call before trim_rotor().
void sample_trim_at_linearization_azimuths(RotorSpec& spec);

/// Adds the trim solution to the operating point of a model linearized about it, as OpenFAST's
/// .lin files carry u_op and x_op: `trim_<input>` for every input of `model` at trim (unit of
/// the input: `trim_theta0`, `trim_theta1c`, `trim_theta1s` in rad, individual pitches, torque),
/// `trim_<state>` for the period average of every fixed-frame first-order state over the orbit
/// stations (the Pitt-Peters inflow `trim_lambda_0`, ...), `trim_target_residual` and
/// `trim_periodicity_residual` of the last Newton iteration, and the info keys `trim_variables`
/// (the trimmed inputs and parameters, comma-separated) and `trim` (converged or the message).
/// Trimmed parameters (shaft_angle) and the trimmed inflow (inflow_ratio, axial_induction) are
/// already parameters of the model's operating point. Names are identifiers (MAT struct fields).
void add_trim_to_operating_point(OperatingPoint& op, const RotorModel& model,
                                 const RotorTrim& trim);

/// Linearizes the trimmed rotor at the `azimuths` stations psi_k = 2 pi k / N of its orbit
/// (sampled by sample_trim_at_linearization_azimuths) and, to check that the stations resolve
/// the harmonics of the coefficients, at the midpoints: throws InputError naming the model file
/// when the Fourier interpolation of the stations misses the midpoints by more than
/// spec.aliasing_tolerance (periodic/sampling_check.hpp). Returns the model at the stations;
/// each sample's operating point carries the trim solution (add_trim_to_operating_point).
PeriodicStateSpace linearize_trimmed_rotor(const RotorSpec& spec, const RotorTrim& trim,
                                           const LinearizationOptions& options = {});

}  // namespace ase
