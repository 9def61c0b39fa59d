#pragma once
/// @file
/// Modal reduction of an assembled beam (or of external M, K) to a modal SecondOrderModel.
///
/// With Phi the retained real modes of K(Omega) x = omega^2 M x (symmetric problem; the
/// gyroscopic matrix is projected, not used to choose the basis), q = Phi eta and
///   M_r = Phi^T M Phi = diag(m_i)               generalized mass (kg, kg m^2, ... per shape scale)
///   K_r = Phi^T K(Omega) Phi = diag(m_i w_i^2)  generalized stiffness
///   C_r = diag(2 zeta_i w_i m_i) + Omega Phi^T G1 Phi   modal damping + gyroscopic coupling
/// Shape scaling: each mode is scaled so that its largest nodal translation (u, v, w) is 1 m,
/// or, for a torsion mode, its largest twist phi is 1 rad; that entry is positive.
///
/// Usage (aeroelastic plants):
///   BeamMatrices bm = assemble(model);
///   ModalModel mm = make_modal_model(bm, omega, {.count = 4});
///   mm.model               // SecondOrderModel, DOFs "mode1".."modeN" (first-order form via
///                          // mm.model.to_state_space())
///   mm.node_shapes         // (6 * nodes) x N, rows node-major [u v w phi w' v'] per node
///   mm.shapes_at(x)        // 6 x N at any span position x (m): spline to aerodynamic strips
///   mm.frequencies(i), mm.types[i], mm.generalized_mass(i)

#include <string>
#include <vector>

#include "asekit/structure/modal_analysis.hpp"

namespace ase {

/// Which modes to keep. Applied in order: type filter, band, then the lowest `count`.
struct BeamModeSelection {
  int count = 10;                 ///< keep at most this many (lowest first)
  double min_frequency = 0;       ///< rad/s, inclusive
  double max_frequency = std::numeric_limits<double>::infinity();  ///< rad/s, inclusive
  std::vector<std::string> types; ///< e.g. {"flap", "torsion"}; empty = all
  std::vector<double> damping;    ///< modal damping ratios per kept mode; last one repeats; empty = 0
};

struct ModalModel {
  SecondOrderModel model;         ///< modal coordinates
  Vector frequencies;             ///< rad/s, of K(Omega) without G
  Vector generalized_mass, generalized_stiffness, damping_ratio;
  std::vector<std::string> types;
  std::vector<std::array<double, 4>> participation;  ///< (axial, lag, flap, torsion)
  Matrix shapes;                  ///< beam DOFs x N (BeamMatrices::dofs order)
  Matrix node_shapes;             ///< (6 * nodes) x N, node-major [u v w phi w' v']; 0 if held
  std::vector<double> node_x;     ///< m
  double rotor_speed = 0;         ///< rad/s the model is built at
  const BeamMatrices* beam = nullptr;  ///< for shapes_at (must outlive the modal model)

  int num_modes() const { return static_cast<int>(frequencies.size()); }
  /// Mode shapes [u v w phi w' v'] (6 x N) at span position x (m), element interpolation.
  Matrix shapes_at(double x) const;
};

/// Builds the modal model at rotor speed omega. Throws InputError when no mode survives the
/// selection (the message gives the selection and the frequencies found).
ModalModel make_modal_model(const BeamMatrices& beam, double omega, const BeamModeSelection& select,
                            const ModeOptions& options = {});

/// Modal reduction of external matrices (Matrix Market import): same selection, DOF names
/// "dof1".. unless `dof_names` is given; node_shapes is empty.
ModalModel make_modal_model(const SparseMatrix& M, const SparseMatrix& K,
                            const BeamModeSelection& select, const ModeOptions& options = {},
                            const std::vector<std::string>& dof_names = {});

}  // namespace ase
