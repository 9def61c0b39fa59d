#pragma once
/// @file
/// Assembly of beams, rigid bodies and joints into one linear structure (a wind turbine, a
/// helicopter, a drivetrain), about an undeformed, non-rotating reference configuration.
///
/// Every component carries its own DOFs in assembly (global) axes before it is joined:
/// - a rigid body: translation of its c.g. and small rotation vector, 6 DOFs;
/// - a beam: its finite-element DOFs with a free root (BeamModel, all fields active), placed by
///   an origin and local axes; node DOFs (u v w phi w' v') give the node translation (u, v, w)
///   and rotation vector (phi, -w', v') in beam axes.
/// The full mass matrix is block diagonal over the components. Joints are linear constraints
/// C q = 0 on the full DOF vector, eliminated exactly, q = T r (T a basis of the kernel of C):
/// - rigid: the two components have the same translation and rotation at the joint point;
/// - revolute about a unit axis n: same translation, same rotation normal to n; the relative
///   rotation alpha = n . (theta_child - theta_parent) is free, loaded by a torsion spring
///   (1/2 k alpha^2) and damper (c alpha'), or held (`locked`: a brake);
/// - gear: the relative rotation of one revolute joint is `ratio` times that of another (a
///   kinematic gearbox: direct gearing for ratio > 0, reverse for < 0).
/// Massless components (a gearbox stage between two springs) are allowed: the coordinates that
/// carry no mass are condensed statically (Guyan, exact for them) before the eigenproblem.
///
/// Not modelled here: steady rotation (the rotating hub frame), preloads (gravity, centrifugal
/// stiffening of the assembly), large motion. Those belong to the nonlinear turbine model.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "asekit/core/second_order_model.hpp"
#include "asekit/structure/beam_assembly.hpp"

namespace ase {

/// A rigid body. Its DOFs are the c.g. translation and the small rotation vector, global axes.
/// Zero mass and inertia make a massless connector (a gearbox stage).
struct RigidBody {
  std::string name;
  double mass = 0;                                    ///< kg, >= 0
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();       ///< m, global position of the c.g.
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< kg m^2 about the c.g., global axes
};

/// A beam placed in the assembly: beam axis x along axes.col(0), section y, z along col(1),
/// col(2); the root (x = 0) at `origin`. The root is free; joints hold it.
struct PlacedBeam {
  std::string name;
  BeamModel model;                                     ///< its root condition is ignored (free)
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();    ///< m, global position of the root
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< columns: beam x, y, z in global axes
  /// Axial preload N(x) (N, tension positive) for the geometric stiffness
  /// int N (v'^2 + w'^2)/2 dx; e.g. the compression of a tower under its own and the tower-top
  /// weight. Empty: none.
  std::vector<double> preload_x, preload;  ///< stations (m) and N there, linear
};

enum class JointKind { rigid, revolute };

/// A joint between two components at a global point. "ground" names the fixed ground.
struct Joint {
  std::string name;
  JointKind kind = JointKind::rigid;
  std::string parent, child;                        ///< component names or "ground"
  Eigen::Vector3d at = Eigen::Vector3d::Zero();     ///< m, global; a node of a beam component
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< revolute: rotation axis (normalized)
  double stiffness = 0;                             ///< revolute: N m/rad, >= 0
  double damping = 0;                               ///< revolute: N m s/rad, >= 0
  bool locked = false;                              ///< revolute: relative rotation held
};

/// Kinematic gear between two revolute joints: alpha_output = ratio alpha_input.
struct Gear {
  std::string name, input, output;  ///< joint names
  double ratio = 1;                 ///< != 0
};

struct Assembly {
  std::vector<RigidBody> bodies;
  std::vector<PlacedBeam> beams;
  std::vector<Joint> joints;
  std::vector<Gear> gears;
};

/// A component's slice of the full DOF vector.
struct ComponentDofs {
  std::string name;
  bool beam = false;
  int first = 0, count = 0;
  int beam_index = -1;  ///< index into AssembledStructure::beams, -1 for a body
};

/// The assembled linear structure  M r'' + C r' + K r = 0  in independent coordinates r, with
/// the full (unconstrained) DOFs q = T r.
struct AssembledStructure {
  Matrix M, C, K;                       ///< reduced, symmetric
  Matrix T;                             ///< full DOFs per reduced coordinate
  Matrix M_full, K_full, C_full;        ///< before the constraints (block-diagonal M)
  std::vector<std::string> full_names;  ///< "component.dof"
  std::vector<std::string> names;       ///< reduced coordinates: the full DOF each one keeps
  std::vector<ComponentDofs> components;
  std::vector<BeamMatrices> beams;           ///< assembled beams (free root), in Assembly order
  std::vector<Eigen::Vector3d> beam_origin;  ///< per beam
  std::vector<Eigen::Matrix3d> beam_axes;    ///< per beam
  std::vector<Eigen::Vector3d> body_cg;      ///< per component (zero for beams)
  /// Named second-order model of the reduced coordinates.
  SecondOrderModel model() const;
  /// Global translation (rows 0-2) and rotation vector (rows 3-5) at point `at` of component
  /// `name`, per full DOF (6 x full size). Throws InputError for an unknown name, or a point
  /// that is not a node of a beam.
  Matrix point_motion(const std::string& name, const Eigen::Vector3d& at) const;
};

/// Builds the assembly. Cost: one beam assembly per beam, one dense LU of the constraints
/// (full size n, cost O(n^2 m)). Throws InputError naming the component or joint: unknown
/// names, a joint point that is not a beam node, a non-unit or zero axis, negative mass,
/// a gear between joints that are not revolute or with ratio 0, redundant constraints that
/// leave nothing to move.
AssembledStructure assemble(const Assembly& a);

/// One undamped mode of an assembled structure.
struct AssemblyMode {
  double frequency = 0;                 ///< rad/s
  Vector shape;                         ///< full DOFs, unit modal mass
  std::vector<double> energy_fraction;  ///< kinetic energy share per component (sums to 1)
};

/// The `count` lowest undamped modes (dense; zero-mass coordinates condensed statically).
/// Cost O(r^3). Rigid-body modes come out with frequency ~0.
std::vector<AssemblyMode> assembly_modes(const AssembledStructure& s, int count);

}  // namespace ase
