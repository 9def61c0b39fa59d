#pragma once
/// @file
/// Rotor model files (YAML, `kind: rotor`; docs/rotor.md): the rotor parameters, the operating
/// condition, the controls, and the trim and linearization settings. Errors give file, line and
/// column.

#include <filesystem>
#include <string>
#include <vector>

#include "asekit/periodic/sampling_check.hpp"
#include "asekit/rotor/rotor_model.hpp"
#include "asekit/rotor/trim.hpp"

namespace ase {

/// How the uniform inflow is set.
enum class InflowModel {
  given,        ///< lambda from the file (operating_point.inflow_ratio)
  momentum,     ///< lambda = mu tan(alpha_s) + CT / (2 sqrt(mu^2 + lambda^2)), solved with the trim
  pitt_peters,  ///< Pitt-Peters dynamic inflow states (RotorParameters::dynamic_inflow), trimmed
                ///< with the orbit
};

struct RotorSpec {
  std::string name;
  RotorParameters rotor;
  InflowModel inflow = InflowModel::given;
  Vector controls = Vector::Zero(3);  ///< theta0, theta1c, theta1s (initial or fixed), rad
  std::vector<std::string> trim_variables;
  std::vector<TrimTarget> trim_targets;
  TrimOptions trim_options;
  int azimuths = 36;  ///< linearization stations per revolution
  /// Largest relative miss of the stations' Fourier interpolation at the midpoints
  /// (rotor_linearization.hpp): more means too few stations for the harmonics present.
  double aliasing_tolerance = kDefaultAliasingTolerance;
  std::filesystem::path source;
};

/// Reads a rotor model file. Throws InputError naming the file, line and key.
RotorSpec read_rotor_spec(const std::filesystem::path& path);

/// True when the YAML file declares `kind: rotor`.
bool is_rotor_file(const std::filesystem::path& path);

/// The operating-point parameters of the spec with their values and units: what `--at` and
/// the sweeps of ase-rlocus and ase-tune set. rotor_speed, advance_ratio, inflow_ratio,
/// shaft_angle, rho (air density), theta0, theta1c, theta1s; a wind turbine also wind_speed,
/// wind_shear, yaw, axial_induction; with the rotor-speed DOF engine_torque or generator_torque.
OperatingPoint rotor_operating_parameters(const RotorSpec& spec);

/// Applies a `name=value` override: a parameter of rotor_operating_parameters() (air_density is
/// accepted for rho, as in the model file) or azimuths; throws InputError listing the names this
/// spec takes for an unknown one.
void apply_override(RotorSpec& spec, const std::string& name, double value);

/// Result of trimming a rotor, with the inflow found (momentum) and the model at trim.
struct RotorTrim {
  TrimResult trim;
  RotorParameters rotor;  ///< parameters at trim (inflow ratio set)
  int inflow_iterations = 0;
  int newton_iterations = 0;  ///< over all inflow iterations
};

/// Averages of every output of `model` over the stations of a trimmed orbit (evenly spaced over
/// one revolution), at the disturbance `w` (empty: none; the free-flight rotors pass the
/// freestream as their gust input). Cost: one model evaluation per station.
Vector orbit_output_averages(const NonlinearModel& model, const TrimResult& trim,
                             const Vector& w = Vector());

/// Trims the rotor: periodic trim of the controls to the targets, wrapped in a fixed-point
/// iteration on the momentum inflow when InflowModel::momentum; with Pitt-Peters the inflow
/// states are part of the periodic orbit (started from lambda_0 = 0.05).
RotorTrim trim_rotor(const RotorSpec& spec);

/// Warnings (for the tools to print) for the blade sections of the trimmed orbit outside the
/// airfoil table: angle of attack, Mach, blade station r/R, azimuth and blade; at most
/// `max_lines` plus a count of the rest. Empty without a table or when it covers the orbit.
std::vector<std::string> airfoil_coverage_warnings(const RotorTrim& trim, int max_lines = 5);

}  // namespace ase
