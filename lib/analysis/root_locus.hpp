#pragma once
/// @file
/// Root loci and operating-point eigenvalue sweeps as result tables: the library call under
/// ase-rlocus (docs/analysis-rlocus.md). A gain locus closes a GainLoop (gain_loop.hpp) around a
/// plant and sweeps the loop gain; an operating-point sweep re-linearizes a model
/// (relinearizable.hpp) over one of its parameters. Either way the eigenvalues are followed by
/// sweep_eigenvalues() (sweep.hpp: refinement where branches come close, bracketed crossings),
/// by continuation in the gain (locus_continuation.hpp) or by shift-and-invert tracking of a
/// few branches (tracked_sweep.hpp).
///
/// Tables of RootLocusResult::document (core/result_table.hpp):
/// - `branches`: one row per branch per parameter value, in sweep order. Columns: the swept
///   parameter by its name (`gain`, `V`, `rotor_speed`, ...), `point` (`grid`: a value of the
///   range, exactly as its decimal text, core/sweep_range.hpp; `refined`: inserted where branches
///   come close; `crossing`: the crossing branch where it meets the imaginary axis, one row per
///   crossing with real = 0, imag = +-omega), `branch` (1-based), `real`, `imag` (1/s),
///   `freq_hz` (|lambda|/2pi), `damping` (-Re/|lambda|), `dominant_states`.
/// - `crossings`: core/axis_crossing.hpp (the schema ase-flutter writes too).
/// - `failed_points` (operating-point sweeps, dense): the points where the model could not be
///   linearized (a rotor trim that does not converge), left out of `branches`: the swept
///   parameter, `point` (`grid`, or `refined` for a refinement or crossing trial point) and
///   `error` (the message, naming the point and the trim residual); metadata `failed_points`
///   counts them. Tracked sweeps stop at such a point with the error naming it.
/// - `zeros` (gain loci only): the open-loop transmission zeros where branches end as
///   |gain| -> infinity, columns `real`, `imag`, `freq_hz`, `damping`.
/// Metadata: parameter, start, step, stop, logarithmic, feedback or the fixed operating point
/// (`at.NAME`), method, evaluations.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "asekit/analysis/gain_loop.hpp"
#include "asekit/analysis/relinearizable.hpp"
#include "asekit/analysis/sweep.hpp"
#include "asekit/core/axis_crossing.hpp"
#include "asekit/core/result_table.hpp"
#include "asekit/core/sweep_range.hpp"

namespace ase {

/// Choices of the root-locus calls.
struct RootLocusOptions {
  int threads = 0;          ///< worker threads, 0 = every core
  int dominant = 3;         ///< dominant states listed per eigenvalue (0 = none; not when tracked)
  int refine_depth = 6;     ///< SweepOptions::max_refinement_depth
  int crossing_steps = 60;  ///< SweepOptions::max_bisections
  bool continuation = false;        ///< gain loci: gain_locus_by_continuation()
  int track = 0;                    ///< > 0: follow the N least-damped modes (tracked_sweep.hpp)
  std::vector<int> track_branches;  ///< or these branches (1-based numbers at the first value)
  bool zeros = true;                ///< gain loci: compute the transmission zeros (table zeros)
  /// (points done, points on the grid), on the calling thread; may be empty.
  std::function<void(std::size_t, std::size_t)> progress;
};

struct RootLocusResult {
  ResultDocument document;  ///< tables branches, crossings (and zeros), metadata (see above)
  SweepResult sweep;        ///< the sweep as computed (branch = column)
  std::vector<int> branch_numbers;      ///< 1-based branch number of each column
  std::vector<AxisCrossing> crossings;  ///< as in the `crossings` table
  std::size_t grid_points = 0;          ///< values of the range
  std::string method_summary;           ///< continuation or tracking report (empty: dense)
  /// Lines for a tool's stderr: points, branches, crossings, evaluations, each crossing.
  std::string summary() const;
};

/// `--feedback SPEC`: `OUTS->INS` (unit gain), `OUTS->INS:NUMBER` (gain times identity; as many
/// outputs as inputs), `OUTS->INS:K.csv` (matrix file, inputs x outputs: io/matrix_file.hpp) or
/// `controller:FILE` (a dynamic controller, io/model_file.hpp, whose inputs are named as plant
/// outputs and outputs as plant inputs). Names are comma-separated.
/// @throws InputError for bad syntax, unknown signal names, a gain matrix of the wrong size;
/// what the file readers throw.
GainLoop parse_feedback(const std::string& spec, const StateSpace& plant);

/// The text a loop is reported by: `spec` when given, else `OUT->IN` of the default loop.
std::string feedback_label(const std::string& spec, const GainLoop& loop);

/// The SISO loop y -> u of a one-input one-output plant.
/// @throws InputError for any other plant (the message asks for a feedback).
GainLoop default_gain_loop(const StateSpace& plant);

/// The root locus of `plant` closed by `loop` (positive feedback, u += k K y) over the gain
/// range `gains` (its name is the first column; usually "gain"). `feedback_label` goes to the
/// metadata. Cost: per gain one O(n^3) eigendecomposition (continuation: O(n^2 m^2); tracked:
/// one factorization per branch), plus the transmission zeros once.
/// @throws InputError for contradicting options (continuation with tracking, both track forms);
/// whatever close_gain_loop, sweep_eigenvalues, gain_locus_by_continuation, track_eigenvalues
/// throw.
RootLocusResult gain_root_locus(const StateSpace& plant, const GainLoop& loop,
                                const SweepRange& gains, const std::string& feedback_label,
                                const RootLocusOptions& options = {});

/// The eigenvalues of `model` re-linearized over `range` (an operating-point parameter), the
/// other parameters at `fixed` (names or aliases; the model's nominal values otherwise).
/// Cost: one linearization and O(n^3) decomposition per point. Continuation does not apply.
/// @throws InputError when `fixed` sets the swept parameter, the model lacks a parameter, or
/// options contradict; whatever the model's linearize() throws.
RootLocusResult operating_root_locus(const std::shared_ptr<const RelinearizableModel>& model,
                                     const SweepRange& range, const OperatingPoint& fixed,
                                     const RootLocusOptions& options = {});

}  // namespace ase
