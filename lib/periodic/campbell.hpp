#pragma once
/// @file
/// Campbell tables: frequencies and damping of the modes of a rotor across operating points
/// (rotor or wind speeds), by MBC + averaging and optionally by Floquet analysis of the MBC
/// model, with modes tracked from point to point by the modal assurance criterion
///   MAC(a, b) = |a^H b|^2 / ((a^H a) (b^H b))
/// of the MBC eigenvectors and labelled by their dominant DOFs (mode_table.hpp).
///
/// Tracking (analysis/mode_tracking.hpp): the modes of the first point open one track each; at
/// every next point tracks and modes are matched by the optimal assignment of largest total MAC
/// against the tracks' last shapes, among the pairs with MAC >= min_mac. A match is flagged
/// low_confidence when its MAC is below mac_threshold or when another mode of the point matches
/// the track within 0.1 of it. Modes left over open new tracks. Floquet rows join the tracks of
/// the averaged modes of the same point: one Floquet mode per averaged mode, by the optimal
/// assignment on the MAC of the periodic
/// shape p at psi = 0 against the averaged mode's eigenspace, ||Q^H p||^2 / ||p||^2 with Q an
/// orthonormal basis of the eigenvector (of all eigenvectors of a repeated eigenvalue, such as
/// the collective and differential modes of an isotropic rotor with even N, whose Floquet modes
/// then take its tracks); their `mac` is that MAC, low_confidence when below mac_threshold.
/// Repeated eigenvalues: at points after the first, the solver's arbitrary basis of the
/// eigenspace is replaced by the projections of the tracks' shapes, so MAC follows the tracks.

#include <string>
#include <variant>
#include <vector>

#include "asekit/core/periodic_state_space.hpp"
#include "asekit/core/result_table.hpp"
#include "asekit/periodic/floquet.hpp"

namespace ase {

struct CampbellPoint {
  double value = 0.0;  ///< the operating parameter (rotor speed, wind speed, ...)
  std::variant<StateSpace, PeriodicStateSpace> model;
  std::string source;  ///< for messages (first file of the point)
};

struct CampbellOptions {
  int num_blades = 0;           ///< 0: from the blade tags
  double mac_threshold = 0.7;   ///< below: low confidence
  double min_mac = 0.3;         ///< below: a new track
  bool floquet = false;         ///< add Floquet rows (periodic points with even azimuths)
  FloquetOptions floquet_options;
};

struct CampbellRow {
  int track = 0;  ///< 1-based
  int point = 0;  ///< 0-based index of the operating point
  double value = 0.0;
  std::string method;  ///< "mbc-average", "mbc-eigen" (time-invariant point), "floquet-mbc"
  double freq_hz = 0.0, damping = 0.0;
  std::complex<double> eigenvalue;
  double mac = 1.0;  ///< against the track's previous shape (1 at the track's first point)
  bool low_confidence = false;
  std::string dominant_dofs;
};

/// Throws InputError (naming the point's source) when the points have different states.
std::vector<CampbellRow> campbell(const std::vector<CampbellPoint>& points, const CampbellOptions& options = {});

/// The rows as the result table `campbell` (core/result_table.hpp; written by
/// io/result_writer.hpp as text, CSV or JSON): columns track, <parameter> (its name and
/// `parameter_unit`), method, freq_hz (Hz), damping, mac, low_confidence (true/false),
/// dominant_dofs, real, imag (1/s). Cost O(rows); no throws.
ResultTable campbell_table(const std::vector<CampbellRow>& rows, const std::string& parameter,
                           const std::string& parameter_unit = "");

}  // namespace ase
