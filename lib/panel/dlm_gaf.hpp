#pragma once
/// @file
/// Generalized aerodynamic forces by the doublet-lattice method (docs/panel.md): for every
/// (Mach, k) pair
///   w / U = slope + i (k / b) h_3/4          (modes and control surfaces: box motion)
///   w / U = -n_z e^{-i (k / b)(x_j - x0)}    (gust columns: unit gust angle w_g / V)
///   dCp = D(k, M)^-1 w,   Q = H_1/4^T diag(A) dCp,
/// with b = c_ref / 2, h the normal displacement of each box and its streamwise slope at the
/// centroid, extrapolated linearly in the box to the downwash point (h_3/4 = h + chord/4 slope)
/// and to the load point (h_1/4 = h - chord/4 slope; as Nastran's force and moment at the
/// aerodynamic grid point). The result is asekit's GafTable (aero/gaf_table.hpp) in Nastran's
/// QHH convention: f_h = q [Q_hh xi + Q_hc delta + Q_hg w_g / V] on the right-hand side,
/// k = omega c_ref / (2 V), harmonic motion e^{+i omega t}.

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "asekit/aero/gaf_file.hpp"
#include "asekit/aero/gaf_table.hpp"
#include "asekit/panel/aic.hpp"
#include "asekit/panel/lifting_surface.hpp"

namespace ase {

/// A lifting-surface model with the motion of its boxes.
struct DlmModel {
  BoxLayout layout;  ///< boxes in the aerodynamic frame
  Symmetry symmetry = Symmetry::none;
  double reference_chord = 0.0;   ///< c_ref (Nastran REFC): k = omega c_ref / (2 V)
  double gust_reference_x = 0.0;  ///< x0 of the gust columns, aerodynamic frame
  std::vector<std::string> mode_names, control_names, gust_names;
  /// Per unit modal coordinate or unit control deflection (rad), boxes x (modes + controls):
  /// normal displacement of each box centroid (along the box normal) and its slope d/dx.
  Eigen::MatrixXd displacement, slope;
  std::string source;                 ///< free text for the GafTable
  std::vector<std::string> warnings;  ///< from building the model (unknown cards, ...)

  int num_modes() const { return static_cast<int>(mode_names.size()); }
  int num_motions() const { return num_modes() + static_cast<int>(control_names.size()); }
};

/// Called after each (Mach, k) pair with the count done and the total (from worker threads,
/// one call at a time).
using DlmProgress = std::function<void(int done, int total)>;

/// [Q_hh Q_hc Q_hg] (modes x (modes + controls + gusts)) at each pair, in the pairs' order.
/// Small models (up to 1000 boxes) run the pairs on all cores, each with one BLAS thread
/// (SingleThreadedBlas); larger ones run the pairs in turn, the influence matrix rows
/// on all cores and the LU in LAPACK (with its own threads).
/// @throws InputError for a model without motions or reference chord, sizes that do not match,
///   Mach >= 1 or k < 0 (normalwash_matrix); NumericalError for a singular influence matrix.
std::vector<ComplexMatrix> dlm_generalized_forces(const DlmModel& model,
                                                  const std::vector<MachK>& pairs,
                                                  const DlmOptions& options = {},
                                                  const DlmProgress& progress = {});

/// The same as GAF tables, one per Mach with k increasing (every Mach must have the same k list).
GafSet dlm_gaf_set(const DlmModel& model, const std::vector<MachK>& pairs,
                   const DlmOptions& options = {}, const DlmProgress& progress = {});

/// Pressure coefficients for given normalwash columns (boxes x columns) of the model's layout.
ComplexMatrix dlm_pressures(const DlmModel& model, double mach, double k, const ComplexMatrix& w,
                            const DlmOptions& options = {});

}  // namespace ase
