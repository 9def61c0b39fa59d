#pragma once
/// @file
/// The single-input plant a continuous or discrete gust drives: x' = A x + g w_g,
/// y = C x + d w_g, cut from a StateSpace by naming the gust input, the outputs and the states
/// to leave out (rigid-body modes).

#include <string>
#include <vector>

#include "asekit/core/state_space.hpp"

namespace ase {

struct GustPlantOptions {
  /// Name of the gust-velocity input: a disturbance (column of G/H) or a control input (column
  /// of B/D) treated as the gust velocity. Empty: the model's only disturbance.
  std::string gust_input;
  /// Output selection (comma-separated names or globs); empty selects every output.
  std::string outputs;
  /// States to remove (names or globs), e.g. rigid-body plunge and pitch angle. Their rows
  /// and columns of A, rows of g and columns of C are dropped. Empty removes none.
  std::string exclude_states;
  /// Roll-off frequency wr (rad/s) of the gust when an output feeds through the gust's rate or
  /// acceleration (fold_gust_derivatives()); 0: 10 x max(1, largest |eigenvalue| of A).
  double rolloff = 0.0;
  /// Refuse plants with an eigenvalue with Re >= -stability_margin (1/s).
  double stability_margin = 0.0;
};

struct GustPlant {
  Matrix A;  ///< n x n
  Vector g;  ///< n: response of x' to a unit gust velocity (1/s per m/s)
  Matrix C;  ///< ny x n
  Vector d;  ///< ny: feed-through of the gust velocity
  std::vector<std::string> output_names, output_units, state_names;
  std::string gust_input;  ///< name of the input used as gust velocity
  /// The gust velocity's rate and acceleration inputs folded into g and d (`<gust>_rate`,
  /// `<gust>_accel`, see extract_gust_plant()); empty when the plant has none.
  std::vector<std::string> gust_derivatives;
  /// Roll-off frequency (rad/s) of the gust states `gust_rolloff.x1..` appended to A; 0 when the
  /// derivatives folded exactly (or there are none).
  double rolloff = 0.0;
  std::vector<std::string> warnings;  ///< e.g. a removed state that still drives kept states
  int num_outputs() const { return static_cast<int>(C.rows()); }
  int num_states() const { return static_cast<int>(A.rows()); }
};

/// A plant driven by a gust velocity w and its derivatives:
/// x' = A x + g w + g1 w' + g2 w'', y = C x + d w + d1 w' + d2 w'' (every output of the plant).
/// Absent derivative columns are zero vectors.
struct GustColumns {
  Matrix A, C;
  Vector g, g1, g2, d, d1, d2;
  std::vector<std::string> output_names;
  std::string gust_input;        ///< for the warning
  bool has_derivatives = false;  ///< the plant has a `<gust>_rate` or `<gust>_accel` column
};

/// The same plant driven by w alone: z' = A z + g w, y = C z + d w, where A and C may have
/// gained roll-off states (appended after the plant's).
struct FoldedGust {
  Matrix A, C;
  Vector g, d;
  std::vector<std::string> rolloff_states;  ///< `gust_rolloff.x1..`; empty when exact
  double rolloff = 0.0;                     ///< wr (rad/s) of those states, 0 when exact
  std::string warning;                      ///< says why roll-offs were needed
};

/// The one rule for a gust's derivatives, used by extract_gust_plant() (ase-gust) and by
/// shape_gust() (ase-tune): with z = x - (g1 + A g2) w - g2 w' the plant is
/// z' = A z + (g + A g1 + A^2 g2) w, y = C z + (d + C g1 + C A g2) w + (d1 + C g2) w' + d2 w''.
/// Exact (same transfer function from w to y) when no output keeps a feed-through of w' or w''
/// (d1 + C g2 = 0 and d2 = 0: displacements, loads by modal displacement). An output that does
/// (a modal velocity or acceleration, a load by force summation) would contain w' or w''
/// itself, which has no finite variance in Dryden or von Karman turbulence; the gust then
/// enters through one (rate only) or two (acceleration) first-order roll-offs 1/(1 + s/wr),
/// whose states give w_r, w_r', w_r'' without derivatives of w, and `warning` says so.
/// `rolloff` <= 0 chooses wr = 10 max(1, largest |eigenvalue| of A), which leaves the spectrum
/// unchanged below wr. Control-input columns B and D of the plant are unchanged by the fold
/// (the roll-off states get zero rows of B).
/// Cost: O(n^2 ny); with a roll-off and rolloff <= 0, one eigenvalue computation.
FoldedGust fold_gust_derivatives(const GustColumns& plant, double rolloff);

/// Cuts the gust plant out of `sys` without checking stability.
/// Gust derivatives: when the list holding the gust input (disturbances, else control inputs)
/// also has `<gust>_rate` and/or `<gust>_accel` (aeroelastic plants: w_g' and w_g''), those
/// columns are part of the gust, not dropped: they are folded by fold_gust_derivatives() over
/// every output of the plant, selected or not (so that the RMS of an output does not depend on
/// the others selected), after the excluded states are removed. With no gust input named,
/// the only disturbance that is not the rate or acceleration of another is taken.
/// Cost: O(n^2 ny); with the roll-off and options.rolloff = 0, one eigenvalue computation.
/// @throws SignalError for unknown names (with close matches); InputError when the gust input
/// is ambiguous or missing (lists the candidates) or nothing is selected.
GustPlant extract_gust_plant(const StateSpace& sys, const GustPlantOptions& options);

/// Throws InputError when A has an eigenvalue with Re >= -margin; the message names the
/// eigenvalues (rad/s and Hz). Eigenvalues at the origin (|lambda| <= 1e-8 (1 + max |lambda|):
/// rigid-body modes) suggest --exclude-states; others say the plant is unstable at this
/// condition (flutter for a complex pair, divergence for a real eigenvalue) and that the RMS
/// is undefined there.
void require_stable(const GustPlant& plant, double margin = 0.0);
/// The same check on eigenvalues already computed.
void require_stable_eigenvalues(const ComplexVector& eigenvalues, double margin = 0.0);

}  // namespace ase
