#pragma once
/// @file
/// What an aeroelastic model file (`kind: aeroelastic`, docs/aeroelastic.md) says, read but not
/// built: read_aeroelastic_spec() parses the YAML or JSON document and checks everything the
/// document alone decides (keys, types, ranges, which combinations are allowed); it opens no
/// other file and computes nothing. build_aeroelastic_setup() (aeroelastic_file.hpp) then reads
/// the files it names (beam model, GAF source, Nastran deck, mode shapes) and builds the modes,
/// the GAF table and the rational fit. A caller can edit a specification between the two steps
/// (a study that changes a damping value or the k list) without writing a file.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "asekit/aero/rational_fit.hpp"
#include "asekit/aeroelastic/aeroelastic_model.hpp"
#include "asekit/aeroelastic/control_loops.hpp"
#include "asekit/aeroelastic/plant_channels.hpp"
#include "asekit/aeroelastic/unit_system.hpp"
#include "asekit/aeroelastic/wing_strips.hpp"
#include "asekit/io/document.hpp"
#include "asekit/io/mode_shapes.hpp"
#include "asekit/panel/lifting_surface.hpp"
#include "asekit/panel/point_modes.hpp"

namespace ase {

/// Where the structure comes from (`structure:` of the file).
enum class StructureSource {
  beam_file,        ///< `structure: {file: beam.yaml, modes: N}`: a beam model and its modes
  modal,            ///< `structure: modal:` generalized masses and frequencies, or matrices
  typical_section,  ///< `structure: typical_section:` the pitch-plunge airfoil per unit span
  mode_shapes,      ///< no `structure:` block with `aero: dlm:`: the modes file's masses
};

/// Where the GAF table comes from (`aero:` of the file).
enum class AeroSource {
  strip_theory,  ///< `aero: strip_theory:` Theodorsen strips over the beam or the section
  gaf_file,      ///< `aero: gaf:` a GAF source file (asekit GAF YAML, OUTPUT4, ...)
  dlm,           ///< `aero: {dlm: deck.bdf, modes: modes.f06}` the doublet lattice
  panels,        ///< `aero: {panels: ..., modes: {points, shapes}}` the doublet lattice of
                 ///< panels and mode shapes given in the file (docs/panel.md)
};

/// `aero: panels:` and `aero: modes:` at points, as read (the box layout, the splines of the
/// modes to the boxes and the control surfaces' boxes are built by the builder).
struct PanelSpec {
  std::vector<LiftingPanel> panels;
  std::vector<std::vector<int>> panel_points;  ///< per panel: the points its spline uses
  std::vector<ControlSurface> controls;
  PointModes modes;   ///< translations at the points
  ModeShapes shapes;  ///< ids, frequencies and generalized masses of the modes
  Symmetry symmetry = Symmetry::none;
  double reference_chord = 0.0;
  double gust_x0 = 0.0;
};

/// `structure: modal:`: diagonal (masses and frequencies, given or in a CSV modes table) or
/// coupled (mass, stiffness and damping matrices).
struct ModalStructureSpec {
  std::string unit;
  Matrix mass_matrix, stiffness_matrix, damping_matrix;  ///< coupled form when non-empty
  std::filesystem::path table;                           ///< CSV: generalized_mass, radians_per_s
  std::vector<double> mass, frequencies;                 ///< kg (or the unit's), rad/s
};

/// `structure: typical_section:` with the mass and the plunge frequency resolved (from
/// `mass_ratio` at the file's density and `frequency_ratio`).
struct TypicalSectionSpec {
  double static_unbalance = 0.0;    ///< x_alpha (semichords, c.g. aft of the axis)
  double radius_of_gyration = 0.0;  ///< r_alpha (semichords)
  double mass = 0.0;                ///< per unit span
  double pitch_frequency = 0.0;     ///< omega_alpha (rad/s)
  double plunge_frequency = 0.0;    ///< omega_h (rad/s)
};

/// A sensor or load output given as a row over the modal coordinates (models without mode
/// shapes: modal data and the typical section).
struct OutputRowSpec {
  std::string name;
  std::vector<double> row;  ///< one coefficient per mode
  std::string unit;
  std::string key;  ///< JSON pointer of the entry (for messages)
};

struct AeroelasticSpec {
  /// A specification read from `document` (read_aeroelastic_spec() fills the rest).
  explicit AeroelasticSpec(Document document) : source(std::move(document)) {}

  Document source;  ///< the parsed file: messages of the builder name file:line:col of a key
  std::filesystem::path path;  ///< the file; names inside it resolve against its folder
  std::string name;            ///< `name`, else the file's stem
  UnitSystem units;
  double density = 1.225;  ///< default density of flutter sweeps

  StructureSource structure_source = StructureSource::beam_file;
  std::filesystem::path beam_file;  ///< beam_file: the beam model (resolved path)
  std::optional<int> beam_modes;    ///< beam_file: `structure/modes` (else the beam file's)
  ModalStructureSpec modal;
  TypicalSectionSpec section;
  std::optional<DampingKind> damping_kind;  ///< `structure/damping` when given
  std::vector<double> damping_values;

  AeroSource aero_source = AeroSource::strip_theory;
  std::filesystem::path gaf_file, dlm_deck, dlm_modes;  ///< resolved paths
  std::optional<double> mach;                           ///< `aero/mach`
  std::vector<double> k;    ///< strip theory and panels (required) or a deck's k list
                            ///< (empty: the deck's MKAERO pairs)
  PanelSpec panel;          ///< AeroSource::panels
  WingStripOptions strips;  ///< strip-theory settings (semichord, axis, hinge, gust, ...)

  FitOptions fit;
  std::vector<ActuatorSpec> actuators;  ///< checked transfer functions; surfaces checked later
  std::vector<ControlLoop> loops;
  std::vector<OutputRowSpec> sensor_rows, load_rows;  ///< modal / typical-section structures
  std::vector<SensorPoint> sensor_points;             ///< beam structures
  std::vector<LoadStation> load_stations;             ///< beam structures
  bool has_outputs = false;                           ///< an `outputs:` block is present
};

/// Reads the document only (no other file, no computation).
/// Cost: parsing the file.
/// @throws InputError "file:line:col: key '/a/b': found X, expected Y" for a missing or
///   misspelled key, a wrong type, a value out of range or an invalid combination.
AeroelasticSpec read_aeroelastic_spec(const std::filesystem::path& path);

}  // namespace ase
