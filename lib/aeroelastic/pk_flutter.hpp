#pragma once
/// @file
/// Flutter by the p-k method on tabulated GAFs (Hassig 1971; as Nastran's PK): for each mode
/// branch at airspeed V, iterate
/// @f[ \left[ M s^2 + \left(C - q \tfrac{b}{V} \tfrac{Q^I(k)}{k}\right) s
///     + (K - q Q^R(k)) \right] \xi = 0, \qquad k = \tfrac{b\,\mathrm{Im}\,s}{V} @f]
/// (Q = Q^R + i Q^I the modal block Q_hh of the table at k, interpolated) until k converges;
/// the root kept is the one closest to the previous iterate. Branches start at the in-vacuo
/// frequencies at the first V and are continued from V to V. Crossings of the damping through
/// zero are refined by bisection in V. Also the eigenvalue sweep of the rational state-space
/// model through the analysis sweep engine (ss_flutter).

#include <functional>
#include <string>
#include <vector>

#include "asekit/aero/gaf_table.hpp"
#include "asekit/aero/rational_fit.hpp"
#include "asekit/aeroelastic/aeroelastic_model.hpp"
#include "asekit/aeroelastic/flutter_result.hpp"

namespace ase {

struct PkOptions {
  GafInterpolation interpolation = GafInterpolation::spline;
  int max_iterations = 100;
  double tolerance = 1e-10;           ///< on k, relative to max(k, 1e-3)
  double bisection_tolerance = 1e-9;  ///< on V, relative
  int max_bisections = 80;
  /// Called after every branch solve of the sweep (may be empty); it may throw Cancelled
  /// (core/cancellation.hpp) to stop the sweep.
  std::function<void()> checkpoint;
};

/// p-k sweep over increasing airspeeds (m/s) at density rho (kg/m^3). k outside the table is
/// clamped to its range (the table should span the flutter k; k = 0 roots use the lowest k
/// with k >= 1e-4). Branch i is mode i; only roots with Im >= 0 are followed.
/// @throws InputError for sizes that do not match, an empty or non-increasing velocity list;
///   NumericalError when the iteration on k does not converge for a branch.
FlutterSweep pk_flutter(const ModalStructure& s, const GafTable& table, double density,
                        const std::vector<double>& velocities, const PkOptions& o = {});

/// Eigenvalue sweep of the state-space model (aeroelastic_state_matrix) over the airspeeds at
/// density rho, through sweep_eigenvalues (tracking, refinement, bracketed crossings). All
/// eigenvalues are branches (both members of complex pairs, aero lag roots); crossings are
/// reported once per complex pair (the member with Im > 0).
FlutterSweep ss_flutter(const ModalStructure& s, const RationalFit& fit, double density,
                        const std::vector<double>& velocities, int threads = 0);

/// A sweep over any flight-condition parameter: density or altitude at fixed V or Mach, ...
/// `values` increasing; `at(value)` gives the flight condition (V, rho) at each value.
struct ConditionSweep {
  std::string param = "velocity";  ///< name reported in the crossings (e.g. "density", "altitude")
  std::vector<double> values;
  std::function<FlightCondition(double)> at;
};

/// p-k over a condition sweep (branches continued from value to value, crossings bisected in
/// the parameter). The velocity overload above is the sweep param = velocity at fixed rho.
/// @throws InputError for an empty or non-increasing list, or conditions with V or rho <= 0.
FlutterSweep pk_flutter(const ModalStructure& s, const GafTable& table, const ConditionSweep& sweep,
                        const PkOptions& o = {});

/// State-space eigenvalue sweep over a condition sweep.
FlutterSweep ss_flutter(const ModalStructure& s, const RationalFit& fit,
                        const ConditionSweep& sweep, int threads = 0);

}  // namespace ase
