#pragma once
/// @file
/// The integration points of an assembled beam and the passes over them that give its energy
/// gradient, tangent stiffness, mass and Coriolis matrices at any deflection (internal to
/// lib/structure; theory in structure/detail/beam_section.hpp and beam_assembly.hpp).
///
/// DOFs: the evaluator numbers the beam's DOFs as if the axial field were active ("augmented"
/// DOFs); the public DOFs (BeamMatrices::dofs) are a subset, and with the axial field inactive
/// the remaining axial DOFs are internal: held at zero for the undeformed matrices, carrying a
/// penalty axial stiffness and condensed out in the rotating linearization.

#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "asekit/core/state_space.hpp"
#include "asekit/structure/beam_model.hpp"
#include "asekit/structure/detail/beam_section.hpp"

namespace ase::detail {

using Triplets = std::vector<Eigen::Triplet<double>>;

struct BeamEvaluator {
  struct Point {
    int element = 0;
    double x = 0, weight = 0;  ///< position (m) and quadrature weight (m)
    KinMatrix B;               ///< kinematic rows over the element's local DOFs
    SectionData section;
  };
  struct BodyPoint {  ///< one of the six points of a rigid body on a node
    int element = 0;
    double x = 0, mass = 0;
    KinMatrix B;
    Eigen::Vector3d offset;  ///< beam axes, from the node (not turned by the pitch)
  };

  BeamModel model;
  std::string who;                            ///< "file: beam 'name'" for messages
  int num_aug = 0;                            ///< augmented DOFs
  std::vector<int> public_to_aug;             ///< index of each public DOF
  std::vector<int> internal;                  ///< augmented DOFs that are not public
  std::vector<std::vector<int>> element_map;  ///< augmented index of each local DOF (-1 held)
  std::vector<Point> points;
  std::vector<BodyPoint> bodies;
  std::vector<std::pair<int, double>> springs;  ///< augmented DOF, stiffness
  Eigen::Vector3d spin_axis{0, 0, 1};           ///< w, beam axes
  Eigen::Vector3d root{0, 0, 0};                ///< root position from the hub centre, beam axes
  bool rotating = false;

  /// Adds the gradient and Hessian of strain + Omega^2 centrifugal energy (+ springs) at the
  /// augmented deflection q. `axial_penalty` > 0 replaces EA by it (inextensible beams).
  void energy(const Vector& q, double omega2, double axial_penalty, Vector* gradient,
              Triplets* hessian) const;
  /// Adds the mass matrix and the Coriolis matrix per unit Omega at the augmented deflection q.
  void inertia(const Vector& q, Triplets* mass, Triplets* coriolis) const;
  /// Penalty axial stiffness for an inextensible beam at rotor speed omega (N).
  double axial_penalty(double omega) const;
};

}  // namespace ase::detail
