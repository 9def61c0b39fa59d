#pragma once
/// @file
/// Lifting surfaces for the vortex- and doublet-lattice methods (docs/panel.md): trapezoidal
/// panels (Nastran CAERO1) in the aerodynamic frame, divided into boxes, and the box layout
/// (Albano & Rodden, AIAA J. 7(2), 1969): the doublet line on each box's quarter-chord line,
/// the load point at its mid-span, the downwash (collocation) point on the three-quarter chord
/// at mid-span, and the centroid (mid-chord at mid-span, Nastran's aerodynamic grid point).
///
/// Aerodynamic frame: x downstream (the free stream is +x), z up, y to the right; lengths in the
/// model's unit. A panel's span direction runs from its root leading edge (point 1) to its tip
/// leading edge (point 4), projected on the y-z plane; its dihedral gamma is the angle of that
/// direction from +y about +x, and its normal n = x x s = (0, -sin gamma, cos gamma) (Nastran's
/// convention: +z for a horizontal panel defined from left to right).

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ase {

using Vector3 = Eigen::Vector3d;

/// A trapezoidal panel with streamwise root and tip chords (CAERO1).
struct LiftingPanel {
  std::string name;      ///< for messages, e.g. "CAERO1 601"
  int first_box_id = 1;  ///< id of its first box; boxes are numbered chordwise first
  Vector3 root_leading_edge = Vector3::Zero();  ///< point 1
  Vector3 tip_leading_edge = Vector3::Zero();   ///< point 4
  double root_chord = 1.0;                      ///< X12 (> 0 unless the tip chord is > 0)
  double tip_chord = 1.0;                       ///< X43
  /// Box edges as fractions of the span (1 -> 4) and of the local chord: strictly increasing
  /// from 0 to 1 (uniform_divisions(n) for n equal boxes).
  std::vector<double> span_divisions{0.0, 1.0};
  std::vector<double> chord_divisions{0.0, 1.0};
  /// Interference group (Nastran IGID): boxes of different groups do not influence each other.
  int group = 1;

  int num_span_boxes() const { return static_cast<int>(span_divisions.size()) - 1; }
  int num_chord_boxes() const { return static_cast<int>(chord_divisions.size()) - 1; }
};

/// n + 1 equally spaced fractions 0, 1/n, ..., 1. @throws InputError for n < 1.
std::vector<double> uniform_divisions(int n);

/// One box of the lattice (all points in the aerodynamic frame).
struct AeroBox {
  int id = 0;     ///< box id (Nastran: panel EID + index)
  int panel = 0;  ///< index of its panel in BoxLayout::panels
  int strip = 0;  ///< spanwise index within the panel (0 at the root)
  int row = 0;    ///< chordwise index within the strip (0 at the leading edge)
  Vector3 inner_doublet = Vector3::Zero();   ///< quarter-chord point of the inner (root-side) edge
  Vector3 outer_doublet = Vector3::Zero();   ///< quarter-chord point of the outer edge
  Vector3 load_point = Vector3::Zero();      ///< quarter chord, mid-span
  Vector3 downwash_point = Vector3::Zero();  ///< three-quarter chord, mid-span
  Vector3 centroid = Vector3::Zero();        ///< mid chord, mid-span
  Vector3 normal = Vector3::UnitZ();
  double chord = 0.0;     ///< streamwise chord at mid-span (the mean chord of a trapezoid)
  double span = 0.0;      ///< width in the panel plane (twice the doublet line's half-span e)
  double area = 0.0;      ///< chord * span
  double dihedral = 0.0;  ///< gamma (rad)
  int group = 1;
};

/// Panels and their boxes, in panel order, each panel's boxes chordwise first, root to tip.
struct BoxLayout {
  std::vector<LiftingPanel> panels;
  std::vector<AeroBox> boxes;
  int num_boxes() const { return static_cast<int>(boxes.size()); }
  /// Index of the box with this id, or -1.
  int box_index(int id) const;
  double total_area() const;
};

/// Normal displacement and streamwise slope d/dx of a box's centroid, along the box normal, for
/// a unit rotation (rad, right-hand rule) about the hinge line through `origin` along the unit
/// vector `axis` (a control surface: Nastran AESURF).
struct BoxMotion {
  double displacement = 0.0, slope = 0.0;
};
BoxMotion hinge_rotation(const AeroBox& box, const Vector3& origin, const Vector3& axis);

/// Divides the panels into boxes.
/// @throws InputError naming the panel: negative chords or both chords zero, a root-to-tip edge
///   of zero length in the y-z plane (points ordered inconsistently: root and tip coincide in
///   span), divisions not strictly increasing from 0 to 1, a box of zero area, repeated box ids.
BoxLayout build_box_layout(std::vector<LiftingPanel> panels);

}  // namespace ase
