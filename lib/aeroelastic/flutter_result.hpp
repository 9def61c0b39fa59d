#pragma once
/// @file
/// Result of a flutter sweep (p-k or state-space eigenvalue sweep) in a common form: tracked
/// eigenvalues per branch and the crossings of the imaginary axis (docs/aeroelastic.md).

#include <complex>
#include <string>
#include <vector>

#include "asekit/core/axis_crossing.hpp"
#include "asekit/core/result_table.hpp"
#include "asekit/core/state_space.hpp"

namespace ase {

/// Where a branch's damping changes sign.
struct FlutterCrossing {
  std::string param = "velocity";  ///< swept parameter
  double value = 0.0;              ///< parameter at Re(lambda) = 0 (refined by bisection)
  double omega = 0.0;              ///< |Im lambda| at the crossing, rad/s
  int branch = 0;                  ///< 0-based branch index (column of FlutterSweep::eigenvalues)
  int direction = 0;               ///< +1 becomes unstable, -1 becomes stable
  /// "flutter" (oscillatory, omega > 0) or "divergence" (real root through 0).
  std::string kind = "flutter";
  /// omega / (2 pi), Hz (= |lambda| / 2 pi there, Re lambda being 0).
  double frequency_hz() const;
};

/// Tracked eigenvalues lambda = s (1/s) over the swept parameter.
struct FlutterSweep {
  std::string param = "velocity";
  std::vector<double> parameters;         ///< in sweep order (may include refinement points)
  ComplexMatrix eigenvalues;              ///< points x branches
  std::vector<std::string> branch_names;  ///< mode names (p-k) or "branch<i>" (state space)
  std::vector<FlutterCrossing> crossings;
};

/// The sweep's crossings in the one crossing schema of asekit (core/axis_crossing.hpp, table
/// `crossings`): parameter = FlutterCrossing::param, 1-based branch, branch_name from
/// branch_names (when there is one), direction, kind; no bracket.
std::vector<AxisCrossing> axis_crossings(const FlutterSweep& sweep);

/// The sweep as result tables (core/result_table.hpp), written by io/result_writer.hpp:
/// `points`, one row per parameter value and branch in sweep order, columns <param> (velocity
/// m/s, density kg/m^3 or altitude m), branch (1-based), freq_hz = |lambda| / 2 pi (Hz),
/// freq_damped_hz = |Im lambda| / 2 pi (Hz), damping = -Re lambda / |lambda|, real, imag
/// (1/s), the vocabulary of docs/tools.md; then `crossings` (axis_crossings above, the value
/// in the parameter's unit). Cost: linear in points x branches; throws nothing but
/// std::bad_alloc.
std::vector<ResultTable> flutter_tables(const FlutterSweep& sweep);

/// Classifies a crossing: divergence when omega <= tol * max(1, omega_ref).
std::string crossing_kind(double omega, double omega_reference);

}  // namespace ase
