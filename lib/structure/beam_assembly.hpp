#pragma once
/// @file
/// Finite-element assembly of a BeamModel, and its linearization when it rotates.
///
/// One energy expression (structure/detail/beam_section.hpp: geometrically exact
/// Euler-Bernoulli kinematics after Hodges & Dowell, NASA TN D-7818, 1974) gives every matrix.
/// Inertia: each section's mass is replaced by four points with its mass, c.g. and second
/// moments, a rigid body by six (exact, since the kinetic and centrifugal energies are quadratic
/// in the point position). A rotating beam has, in the frame turning at Omega about the unit
/// axis w, the kinetic energy 1/2 sum mu |P' + Omega w x P|^2 and so the centrifugal potential
/// V = -1/2 Omega^2 sum mu |S P|^2, S = I - w w^T.
///
/// - assemble(): the undeformed, unloaded state: mass M, Coriolis G1 (per unit Omega,
///   G1 = sum 2 mu J^T [w]x J with J = dP/dq) and elastic stiffness K0.
/// - BeamMatrices::steady(Omega): the steady equilibrium q0 of the rotating beam under its
///   centrifugal loads (Newton on the exact energy, continuation in Omega^2) and the
///   linearization about it, M(q0) q'' + Omega G1(q0) q' + K_T(q0) q = 0, K_T the tangent of
///   strain plus centrifugal energy. The centrifugal tension, spin softening, propeller moment,
///   the c.g.-offset flap-torsion coupling, the couplings through the steady bending moments and
///   the stretched length all come from that one expression. With the axial DOF inactive the
///   beam is inextensible: internal axial DOFs carry a penalty stiffness and are condensed out
///   (the foreshortening constraint); with it active the axial motion and its Coriolis coupling
///   with lag are kept.

#include <Eigen/SparseCore>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "asekit/core/second_order_model.hpp"
#include "asekit/structure/beam_model.hpp"

namespace ase::detail {
struct BeamEvaluator;
}

namespace ase {

using SparseMatrix = Eigen::SparseMatrix<double>;

/// One retained DOF of the assembled model.
struct BeamDof {
  std::string name;   ///< "n3.w", "n3.w_slope", "e2.phi.1" (element-interior Lagrange node)
  DofKind kind;
  int node = -1;      ///< node index (0 = root), -1 for an element-interior DOF
  int element = -1;   ///< element index for interior DOFs
};

/// Linearization of a rotating beam about its steady equilibrium at one rotor speed.
struct SteadyRotation {
  double rotor_speed = 0;  ///< Omega, rad/s
  Vector deflection;       ///< q0, the steady equilibrium (BeamMatrices::dofs order)
  SparseMatrix M, G, K;    ///< M(q0), Omega G1(q0) (skew), tangent stiffness (symmetric)
  int iterations = 0;      ///< Newton iterations over all continuation steps
};

/// Assembled beam: matrices over the free (active, unconstrained) DOFs.
struct BeamMatrices {
  SparseMatrix M, G1, K0;          ///< undeformed state: mass, Coriolis per unit Omega, elastic
  std::vector<BeamDof> dofs;
  std::vector<double> node_x;      ///< node positions (m)
  std::vector<std::array<int, kNodeDofs>> node_dof;  ///< free index of each node DOF or -1
  /// Per element: free index (or -1) of each Lagrange node of u and of phi, root to tip.
  std::vector<std::vector<int>> element_axial, element_torsion;
  int axial_order = 3, torsion_order = 3;
  double rotor_speed = 0;          ///< speed given in the model (rad/s)
  bool rotating = false;           ///< the model has a rotation block
  std::string name;

  /// The beam and its integration points (internal; what steady() evaluates).
  std::shared_ptr<const detail::BeamEvaluator> evaluator;

  int size() const { return static_cast<int>(dofs.size()); }
  /// Linearization about the steady equilibrium at rotor speed omega (rad/s); for a beam that
  /// does not rotate, or omega = 0: M, G = 0, K0. Cost: a few Newton iterations, each one pass
  /// over the integration points and a sparse factorization.
  /// @throws NumericalError when the equilibrium is not found (the message names the beam and
  /// the speed), e.g. a free beam flung by the centrifugal load.
  SteadyRotation steady(double omega) const;
  /// The model at rotor speed Omega (rad/s): M, Cd, K of steady(Omega), named DOFs.
  SecondOrderModel at(double omega) const;
  /// Field values [u v w phi w' v'] (6 x cols) at span position x (m) for DOF vectors q
  /// (size() x cols), interpolated with the element shape functions. Throws InputError when x
  /// lies outside 0..L.
  Matrix fields_at(double x, const Matrix& q) const;
};

/// Validates and assembles. Throws InputError (BeamModel::validate) on bad input.
BeamMatrices assemble(const BeamModel& model);

}  // namespace ase
