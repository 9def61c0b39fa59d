#pragma once
/// @file
/// Aerodynamic strips on a straight beam wing from its modal model: Theodorsen strip-theory
/// input (lib/aero StripModel) with the beam's mode shapes interpolated at the strip centres.
///
/// Kinematics (beam frame of docs/structure.md for a wing: x span, y aft, z up): plunge of the
/// elastic axis w = flap displacement `w` (m, up); the section twist `phi` is a right-hand
/// rotation about +x, which lifts points aft of the axis (z = w + y phi), i.e. nose DOWN, so the
/// aerodynamic pitch (nose up) is theta = -phi.

#include <string>
#include <vector>

#include "asekit/aero/strip_theory.hpp"
#include "asekit/structure/modal_model.hpp"

namespace ase {

/// A uniform straight wing with an optional trailing-edge flap.
struct WingStripOptions {
  int strips = 40;                          ///< equal-width strips from root to tip
  double semichord = 1.0;                   ///< b (m), also the reference semichord of k
  double axis = 0.0;                        ///< a: elastic axis aft of the midchord, in semichords
  double hinge = 1.0;                       ///< c: flap hinge aft of the midchord (>= 1: no flap)
  double flap_start = 0.0, flap_end = 0.0;  ///< spanwise flap extent (m)
  std::string flap_name = "flap";
  bool gust = false;              ///< add one uniform vertical gust column "gust"
  double gust_reference_x = 0.0;  ///< m, streamwise (midchord of every strip at x = 0)
};

/// The strip model; mode names follow the modal model's DOF names.
StripModel wing_strip_model(const ModalModel& mm, double span,
                            const WingStripOptions& o);

}  // namespace ase

#include "asekit/aeroelastic/plant_channels.hpp"
#include "asekit/structure/beam_model.hpp"

namespace ase {

/// Sensor and load coefficients of a straight beam wing (plant_channels.hpp conventions): sensor
/// rows from the mode shapes, modal-displacement loads from EI w'', -(EI w'')' and GJ phi' of each
/// mode (derivatives of the element polynomials at the station), inertial load rows by quadrature
/// of the beam's mass, c.g. offset and radii of gyration (and its point masses) outboard of the
/// station, and the aerodynamic load rows by the strip theory of `o` at the reduced
/// frequencies k. Only the flap (w) and torsion (phi) fields carry loads. A station's aerodynamic
/// load takes the strips whose centre lies outboard of it: put stations on strip boundaries.
/// @throws InputError for a station or sensor outside [0, span] or duplicate names.
StructuralOutputs wing_structural_outputs(const ModalModel& mm,
                                          const BeamModel& beam,
                                          const WingStripOptions& o, const std::vector<double>& k,
                                          const std::vector<SensorPoint>& sensors,
                                          const std::vector<LoadStation>& loads);

}  // namespace ase
