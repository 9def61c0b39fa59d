#pragma once
/// @file
/// The one sweep-and-track engine of asekit (ase-rlocus, the state-space sweep of ase-flutter,
/// any parameter study of eigenvalues): evaluates a parameter-dependent state matrix A(p) on a
/// grid in parallel, tracks eigenvalue branches between steps (branch_tracking.hpp), refines the
/// step where branches come close, and locates crossings of the imaginary axis by a bracketing
/// search (secant steps with the Illinois correction, safeguarded by bisection).
///
/// Usage:
/// @code
///   auto a_of_k = [&](double k) { return static_feedback(plant, k * K, outs, ins).A(); };
///   SweepResult r = sweep_eigenvalues(a_of_k, parse_sweep_range("gain=0:0.1:5", false,
///   "--sweep").values());
///   // r.eigenvalues(point, branch), r.parameters[point], r.crossings
/// @endcode

#include <complex>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "asekit/analysis/branch_tracking.hpp"
#include "asekit/core/state_space.hpp"

namespace ase {

/// A(p): the state matrix at parameter value p (always the same size). Called concurrently from
/// several threads: it must not modify shared state. May throw; the first exception propagates.
using StateMatrixFunction = std::function<Matrix(double parameter)>;

/// Per-eigenvalue text labels of one point (for example the dominant states), called in the
/// worker threads for every point kept in the result: labels(A, eigenvalues)[k] labels
/// eigenvalues(k).
using EigenvalueLabeler =
    std::function<std::vector<std::string>(const Matrix& A, const ComplexVector& eigenvalues)>;

/// Choices of sweep_eigenvalues().
struct SweepOptions {
  int threads = 0;  ///< worker threads; 0 = std::thread::hardware_concurrency()
  /// The values are a geometric progression: refinement and bisection use geometric midpoints
  /// sqrt(p_a p_b) (same-sign values) instead of (p_a + p_b) / 2.
  bool logarithmic = false;
  /// An interval is halved (recursively, at most max_refinement_depth times) when some branch
  /// moves by more than `ambiguity_fraction` times its distance to the nearest other eigenvalue.
  double ambiguity_fraction = 0.5;
  int max_refinement_depth = 6;
  /// The bracketing search on a crossing (Illinois secant steps; a bisection when a step would
  /// leave the bracket) stops when the bracket or the change of the estimate is below
  /// crossing_tolerance * max(|p|, 1), when |Re lambda| < 1e-15 max(1, |lambda|), or after
  /// max_bisections trial points.
  double crossing_tolerance = 1e-10;
  int max_bisections = 60;
  /// |Re lambda| <= axis_tolerance * max(1, |lambda|) counts as on the axis: a branch that only
  /// touches the axis (rigid-body pole at 0) is not reported as a crossing.
  double axis_tolerance = 1e-12;
  TrackingOptions tracking;
  EigenvalueLabeler labeler;  ///< empty: SweepResult::labels stays empty
  /// A point where A(p) throws NumericalError (an operating point whose trim does not
  /// converge) is recorded in SweepResult::failed and left out, and the sweep goes on: branches
  /// are tracked from the previous point to the next one, a failed refinement midpoint ends the
  /// refinement of its interval, a failed trial point ends its crossing search with the bracket
  /// reached. When no grid point can be evaluated, NumericalError naming the first failure.
  /// Off: the first exception propagates (other exceptions always do).
  bool skip_failed_points = false;
  /// Called on the calling thread after each chunk: (points done, points total on the grid).
  std::function<void(std::size_t, std::size_t)> progress;
};

/// A branch passing through the imaginary axis.
struct Crossing {
  int branch = 0;          ///< column of SweepResult::eigenvalues
  double parameter = 0.0;  ///< where Re lambda = 0 (bracketing search, then linear interpolation)
  double omega = 0.0;      ///< |Im lambda| at the crossing, rad/s
  double frequency_hz() const;
  /// +1: Re lambda goes from < 0 to > 0 in the sweep direction (becomes unstable), -1: back.
  int direction = 0;
  double bracket_low = 0.0;   ///< final bracket end on the start side (Re of the start sign)
  double bracket_high = 0.0;  ///< final bracket end on the other side
};

/// A point of a sweep where A(p) could not be evaluated (SweepOptions::skip_failed_points).
struct FailedPoint {
  double parameter = 0.0;
  std::string message;      ///< what A(p) threw
  bool refinement = false;  ///< a refinement midpoint or crossing trial point, not a grid value
};

/// Tracked eigenvalues. Branch b is eigenvalue b of the first point (ordered by |Im|, Im > 0
/// first, then Re) and is followed through the sweep; complex pairs give two branches.
struct SweepResult {
  std::vector<double> parameters;  ///< grid values and inserted refinement points, in sweep order
  std::vector<char> refined;       ///< 1 for inserted points, 0 for grid points
  ComplexMatrix eigenvalues;       ///< (points x branches): eigenvalues(point, branch)
  /// labels[point][branch] from SweepOptions::labeler (empty when no labeler).
  std::vector<std::vector<std::string>> labels;
  std::vector<Crossing> crossings;  ///< in sweep order
  std::size_t evaluations = 0;      ///< calls of A(p), including refinement and bisection
  std::vector<FailedPoint> failed;  ///< in sweep order (skip_failed_points); not in `parameters`
};

/// Sweeps A(p) over `parameters` (monotonic, at least one value). Points are decomposed in
/// parallel chunks; tracking, refinement and bisection run on the calling thread in order, so the
/// result does not depend on the number of threads. Cost: O(n^3) per evaluation.
/// @throws InputError when `parameters` is empty or not strictly monotonic;
/// DimensionError when A(p) changes size or is not square; whatever A(p) throws.
SweepResult sweep_eigenvalues(const StateMatrixFunction& state_matrix,
                              const std::vector<double>& parameters,
                              const SweepOptions& options = {});

}  // namespace ase
