#pragma once
/// @file
/// Input description of a rotating or non-rotating beam (blade, tower, wing, shaft, cable):
/// spanwise property tables, mesh, active DOFs, boundary conditions, point masses, springs and
/// rotation. Theory and conventions: docs/structure.md.
///
/// Frames. The beam frame has x along the reference axis from the root (x = 0) to the tip
/// (x = L), y in the plane of rotation (lag, edgewise; the chord direction at zero pitch) and
/// z out of that plane (flap, flapwise), right-handed. Section axes (y_s, z_s) are the beam axes
/// rotated by the local pitch + structural twist angle theta about +x (right-hand rule):
/// y_s = (0, cos theta, sin theta), z_s = (0, -sin theta, cos theta).
///
/// Nodal DOFs (RCAS order "ue v w phi w' v'"): u axial (m), v lag (m), w flap (m), phi torsion
/// (rad, about +x), w' flap slope (rad, = dw/dx; section rotation about -y), v' lag slope (rad,
/// = dv/dx; rotation about +z). Axial and torsion fields use Lagrange elements of order 1..3
/// whose interior nodes are element DOFs; flap and lag use cubic Hermite elements.

#include <array>
#include <string>
#include <vector>

namespace ase {

/// A property along the span as (x/L, value) pairs, linearly interpolated; x/L is normalized
/// by the beam's reference length. One pair means a uniform value. Evaluation outside the first
/// and last station throws InputError (the flexible length must lie inside the table).
struct PropertyTable {
  std::vector<double> x;      ///< stations x/L, strictly increasing
  std::vector<double> value;  ///< value at each station
  bool empty() const { return x.empty(); }
  /// Linear interpolation at xi = x/L. Precondition: validated, not empty.
  double at(double xi) const;
  static PropertyTable uniform(double v) { return {{0.0, 1.0}, {v, v}}; }
};

/// Section properties along the span. Units SI. Stiffnesses refer to the tension centre,
/// offsets are measured in the section axes (y_s, z_s) from the beam reference line.
///
/// Mass radii of gyration are about the section c.g.: mass_radius_y = sqrt(int y_s^2 dm / m)
/// measures the spread of mass ALONG y_s (the chord), so it gives the rotary inertia about z_s
/// (lag rotation, m k_y^2) and, with mass_radius_z, the polar inertia m (k_y^2 + k_z^2).
/// RCAS's BKMYY is mass_radius_y, BKMZZ is mass_radius_z (Bir, NREL/TP-500-35328, 2005: the
/// manual's wording "about Y" is wrong; BKMYY is the spread along Y, as its Table 7 lag shows).
struct SectionTables {
  PropertyTable mass;            ///< kg/m (required, > 0)
  PropertyTable ei_flap;         ///< N m^2, bending about y_s (displacement along z_s)
  PropertyTable ei_lag;          ///< N m^2, bending about z_s (displacement along y_s)
  PropertyTable ei_cross;        ///< N m^2, coupling of the two curvatures (default 0)
  PropertyTable gj;              ///< N m^2 (required when torsion is active)
  PropertyTable ea;              ///< N (required when axial is active)
  PropertyTable mass_radius_y;   ///< m, spread along y_s about the c.g. (default 0)
  PropertyTable mass_radius_z;   ///< m, spread along z_s about the c.g. (default 0)
  PropertyTable cg_y, cg_z;      ///< m, c.g. offset from the reference line (default 0)
  PropertyTable tc_y, tc_z;      ///< m, tension-centre offset (default 0)
  PropertyTable ea_y, ea_z;      ///< m, elastic-axis offset (default 0); see BeamModel
  PropertyTable twist;           ///< rad, structural twist added to the pitch (default 0)
  /// m, k_A: polar radius of gyration of the axial stiffness about the tension centre
  /// (sqrt(int E r^2 dA / EA)); gives the tension-torsion ("trapeze") stiffness T k_A^2 of
  /// Hodges & Dowell (NASA TN D-7818). Default 0: no trapeze effect. For a homogeneous section
  /// k_A equals the polar mass radius sqrt(k_y^2 + k_z^2).
  PropertyTable tension_radius;

  /// Every table, for loops over all properties (stations, validation).
  std::vector<const PropertyTable*> all() const {
    return {&mass, &ei_flap, &ei_lag, &ei_cross, &gj, &ea, &mass_radius_y, &mass_radius_z,
            &cg_y, &cg_z, &tc_y, &tc_z, &ea_y, &ea_z, &twist, &tension_radius};
  }
};

/// How `elements` places the nodes.
enum class MeshKind {
  uniform,   ///< `elements` equal elements
  /// A node at every station of the property tables, each station interval split evenly into
  /// as many elements as it takes to make none longer than length / `elements`: a steep change
  /// of the properties (a blade root) then never falls inside an element.
  stations,
};

/// Which fields carry DOFs (RCAS's active-DOF flags; slopes go with their displacement).
struct ActiveDofs {
  bool axial = true;    ///< u
  bool lag = true;      ///< v, v'
  bool flap = true;     ///< w, w'
  bool torsion = true;  ///< phi
};

/// Kinds of nodal DOF, in the per-node order.
enum class DofKind { axial = 0, lag = 1, flap = 2, torsion = 3, flap_slope = 4, lag_slope = 5 };
inline constexpr int kNodeDofs = 6;
const char* dof_kind_name(DofKind k);  ///< "u", "v", "w", "phi", "w'", "v'"

/// Root (x = 0) boundary condition. `clamped` removes all root DOFs; `pinned` removes u, v, w
/// and phi but leaves the slopes free (cables); `free` removes none (springs may hold it).
enum class Boundary { clamped, pinned, free };

/// A spring from a node DOF to ground (spring boundary conditions, support stiffness).
struct GroundSpring {
  double x = 0;        ///< m from the root; must be a node
  DofKind dof = DofKind::flap;
  double stiffness = 0;  ///< N/m or N m/rad, > 0
};

/// A rigid body attached rigidly to a node (tip mass, hub, nacelle). Its c.g. sits at `offset`
/// (beam axes, m) from the node: the rigid offset. Inertia about its own c.g. in beam axes.
struct PointMass {
  std::string name;
  double x = 0;        ///< m from the root; must be a node
  double mass = 0;     ///< kg, > 0
  std::array<double, 3> offset{0, 0, 0};
  std::array<double, 6> inertia{0, 0, 0, 0, 0, 0};  ///< kg m^2: Ixx Iyy Izz Ixy Ixz Iyz
};

/// Steady rotation about an axis through the hub centre. The rotor frame has X radial and Z
/// along the rotation axis; the beam root is at X = hub_radius and the beam axis is coned up
/// by `precone` (x = cos(b) X + sin(b) Z), so the angular velocity in beam axes is
/// Omega (sin b, 0, cos b). precone = pi/2 spins the beam about its own axis (shaft).
struct Rotation {
  double speed = 0;       ///< rad/s
  double hub_radius = 0;  ///< m
  double precone = 0;     ///< rad
};

/// One beam. Properties are evaluated at x/L = x / reference_length.
///
/// Elastic-axis offsets: nodes lie on the elastic axis; when ea_y/ea_z are given, c.g. and
/// tension-centre offsets (measured from the reference line) are taken relative to the elastic
/// axis (offset differences), and the small inclination of a varying elastic axis is neglected.
struct BeamModel {
  std::string name = "beam";
  std::string source;            ///< file the model came from (for messages)
  double length = 0;             ///< flexible length L (m)
  double reference_length = 0;   ///< normalizes x/L of the tables; 0 = length
  int elements = 10;             ///< mesh size when node_x is empty (see MeshKind)
  MeshKind mesh = MeshKind::uniform;
  std::vector<double> node_x;    ///< optional node positions (m), 0 ... length
  SectionTables properties;
  double pitch = 0;              ///< rad, added to the structural twist
  ActiveDofs active;
  int axial_order = 3;           ///< Lagrange order of u per element (1..3)
  int torsion_order = 3;         ///< Lagrange order of phi per element (1..3)
  int gauss_points = 6;          ///< per element (2..10)
  Boundary root = Boundary::clamped;
  std::vector<GroundSpring> springs;
  std::vector<PointMass> masses;
  Rotation rotation;
  std::vector<double> modal_damping;  ///< damping ratios for the modal model (last repeats)

  /// Throws InputError naming the source, the item and the value when the model is unusable:
  /// non-increasing stations, non-positive mass or stiffness, missing properties, bad orders.
  void validate() const;
  /// Node positions actually used (m).
  std::vector<double> nodes() const;
};

}  // namespace ase
