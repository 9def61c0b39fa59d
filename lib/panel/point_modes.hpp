#pragma once
/// @file
/// A doublet-lattice model without a Nastran deck (docs/panel.md, "Panels in YAML"): panels and
/// their box divisions, and the mode shapes given as translations at points, as ISAC's DLAT
/// input gives them (Adams & Hoadley, NASA TM-107732, 1993). Each panel's boxes move with an
/// infinite-plate spline (Harder & Desmarais, J. Aircraft 9(2), 1972: SurfaceSpline, as Nastran
/// SPLINE1) in the panel's plane through the normal translation n . t of its points.

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "asekit/panel/dlm_gaf.hpp"

namespace ase {

/// Mode shapes at points, in the aerodynamic frame.
struct PointModes {
  Eigen::MatrixX3d points;                     ///< positions (x, y, z)
  std::vector<std::string> names;              ///< one per mode
  std::vector<Eigen::MatrixX3d> translations;  ///< per mode: points x 3 (x, y, z)
};

/// A control surface: the listed boxes rotate about a hinge line (as Nastran AESURF/AELIST).
struct ControlSurface {
  std::string name;
  Vector3 hinge_point = Vector3::Zero();
  Vector3 hinge_axis = Vector3::UnitY();  ///< rotation by the right-hand rule (normalized)
  std::vector<int> box_ids;               ///< ids of the boxes that rotate
  double effectiveness = 1.0;             ///< EFF
};

/// Appends the control surfaces' columns to the model's motions (after its modes and earlier
/// controls). @throws InputError naming the surface for a box id of no box, a hinge axis of
/// zero length, or no boxes.
void add_control_surfaces(DlmModel& model, const std::vector<ControlSurface>& controls);

/// The model of `layout` (symmetry about y = 0, c_ref, gust station x0, a gust column "gust"
/// when `gust`) with the modes of `modes`: panel p is splined through the points listed in
/// `panel_points[p]` (0-based rows of modes.points; all points when the list is empty or
/// absent). Cost: one SurfaceSpline per panel, O(points^3).
/// @throws InputError for c_ref <= 0, no modes, translations that do not match the points, a
///   point index out of range, or (naming the panel) points that are collinear in its plane.
DlmModel point_mode_dlm_model(BoxLayout layout, Symmetry symmetry, double reference_chord,
                              double gust_reference_x, const PointModes& modes,
                              const std::vector<std::vector<int>>& panel_points = {},
                              bool gust = true);

}  // namespace ase
