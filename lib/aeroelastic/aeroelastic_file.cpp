#include "asekit/aeroelastic/aeroelastic_file.hpp"

#include <cmath>
#include <numbers>

#include "asekit/aero/gaf_file.hpp"
#include "asekit/aero/strip_theory.hpp"
#include "asekit/aeroelastic/deck_flutter.hpp"
#include "asekit/aeroelastic/wing_strips.hpp"
#include "asekit/io/csv_table.hpp"
#include "asekit/io/document_reader.hpp"
#include "asekit/io/mode_shapes.hpp"
#include "asekit/panel/nastran_aero_model.hpp"
#include "asekit/panel/point_modes.hpp"
#include "asekit/structure/beam_assembly.hpp"
#include "asekit/structure/beam_file.hpp"

namespace ase {

namespace {

/// The structure of `structure: modal:`: diagonal modal mass and stiffness m_i omega_i^2, no
/// damping unless `damping:` is given, or the coupled matrices (checked symmetric, M positive
/// definite).
void build_modal_structure(const DocumentReader& r, const AeroelasticSpec& spec,
                           AeroelasticSetup& s) {
  const std::string p = "/structure/modal";
  const ModalStructureSpec& m = spec.modal;
  s.structure.unit = m.unit;
  if (m.mass_matrix.size() > 0) {
    const auto n = m.mass_matrix.rows();
    s.structure.M = m.mass_matrix;
    s.structure.K = m.stiffness_matrix;
    s.structure.C = m.damping_matrix;
    const Eigen::LLT<Matrix> llt(0.5 * (s.structure.M + s.structure.M.transpose()));
    if (llt.info() != Eigen::Success ||
        (s.structure.M - s.structure.M.transpose()).norm() > 1e-12 * s.structure.M.norm())
      r.fail(p + "/mass_matrix", "expected a symmetric positive definite matrix");
    if ((s.structure.K - s.structure.K.transpose()).norm() > 1e-12 * s.structure.K.norm())
      r.fail(p + "/stiffness_matrix", "expected a symmetric matrix");
    for (Eigen::Index i = 0; i < n; ++i)
      s.structure.names.push_back("mode" + std::to_string(i + 1));
    return;
  }
  std::vector<double> mass = m.mass, omega = m.frequencies;
  if (!m.table.empty()) {
    const CsvTable t = read_csv_table(m.table);
    const std::size_t cm = t.column("generalized_mass"), cw = t.column("radians_per_s");
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      mass.push_back(t.number(i, cm));
      omega.push_back(t.number(i, cw));
    }
  }
  if (mass.empty() || mass.size() != omega.size())
    r.fail(p, "found " + std::to_string(mass.size()) + " masses and " +
                  std::to_string(omega.size()) + " frequencies, expected the same count >= 1");
  const int n = static_cast<int>(mass.size());
  s.structure.M = Matrix::Zero(n, n);
  s.structure.C = Matrix::Zero(n, n);
  s.structure.K = Matrix::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    if (!(mass[i] > 0.0) || !(omega[i] >= 0.0))
      r.fail(p, "mode " + std::to_string(i + 1) + ": mass " + format_double(mass[i]) +
                    ", frequency " + format_double(omega[i]) +
                    "; expected mass > 0, frequency >= 0");
    s.structure.M(i, i) = mass[i];
    s.structure.K(i, i) = mass[i] * omega[i] * omega[i];
    s.structure.names.push_back("mode" + std::to_string(i + 1));
  }
}

void structure_from_mode_shapes(const DocumentReader& r, const ModeShapes& modes,
                                AeroelasticSetup& s) {
  try {
    const ModalStructure m = modal_structure_from_modes(modes);
    s.structure.M = m.M;
    s.structure.C = m.C;
    s.structure.K = m.K;
    s.structure.names = m.names;
  } catch (const InputError& e) {
    r.fail("/aero/modes", e.what());
  }
}

/// `aero: panels:` the doublet lattice of the file's panels, splined to its mode shapes at
/// points, at the file's Mach and k list.
GafSet build_panel_gafs(const DocumentReader& r, const AeroelasticSpec& spec, AeroelasticSetup& s) {
  const PanelSpec& p = spec.panel;
  DlmModel model;
  try {
    model = point_mode_dlm_model(build_box_layout(p.panels), p.symmetry, p.reference_chord,
                                 p.gust_x0, p.modes, p.panel_points);
    add_control_surfaces(model, p.controls);
  } catch (const InputError& e) {
    r.fail("/aero/panels", e.what());
  }
  GafSet set;
  try {
    set = dlm_gaf_set(model, mkaero_pairs({spec.mach.value_or(0.0)}, spec.k));
  } catch (const InputError& e) {
    r.fail("/aero/k", e.what());
  }
  if (spec.structure_source == StructureSource::mode_shapes)
    structure_from_mode_shapes(r, p.shapes, s);
  return set;
}

/// `aero: {dlm: deck.bdf, modes: modes.f06[, k: [...]]}` (docs/panel.md): the GAF set by the
/// doublet-lattice method at the Mach of `/aero/mach` (the deck's MKAERO pairs at that Mach, or
/// its k list with `k:`; every deck pair without `mach:`). With the structure from the modes
/// file: M = diag(generalized mass), K = diag(m (2 pi f)^2).
GafSet build_dlm_gafs(const DocumentReader& r, const AeroelasticSpec& spec, AeroelasticSetup& s) {
  NastranAeroModel aero;
  ModeShapes modes;
  try {
    aero = read_nastran_aero_model(spec.dlm_deck);
  } catch (const InputError& e) {
    r.fail("/aero/dlm", e.what());
  }
  try {
    modes = read_mode_shapes(spec.dlm_modes);
  } catch (const InputError& e) {
    r.fail("/aero/modes", e.what());
  }
  std::vector<MachK> pairs;
  if (!spec.k.empty()) {
    pairs = mkaero_pairs({spec.mach.value_or(0.0)}, spec.k);
  } else {
    for (const MachK& p : aero.mach_k)
      if (!spec.mach || p.mach == *spec.mach) pairs.push_back(p);
    if (pairs.empty()) pairs = aero.mach_k;
    if (pairs.empty())
      r.fail("/aero/k", "the deck has no MKAERO1/MKAERO2 card: give the reduced frequencies");
  }
  GafSet set;
  try {
    set = dlm_gaf_set(nastran_dlm_model(aero, modes), pairs);
  } catch (const InputError& e) {
    r.fail("/aero/dlm", e.what());
  }
  if (spec.structure_source == StructureSource::mode_shapes)
    structure_from_mode_shapes(r, modes, s);
  return set;
}

/// The pitch-plunge airfoil per unit span, coordinates plunge w (m, up) and pitch theta (rad,
/// nose up) about the elastic axis (a, b of aero/strip_theory):
/// M = [m, -m x_a b; -m x_a b, m r_a^2 b^2], K = diag(m omega_h^2, m r_a^2 b^2 omega_a^2). The
/// minus sign: the c.g. x_a b aft of the axis moves DOWN by x_a b theta when the nose pitches up.
void build_typical_section(const TypicalSectionSpec& t, double b, AeroelasticSetup& s) {
  const double m = t.mass, xa = t.static_unbalance, ra = t.radius_of_gyration;
  const double Ia = m * ra * ra * b * b;
  s.structure.M = Matrix{{m, -m * xa * b}, {-m * xa * b, Ia}};
  s.structure.K = Matrix{{m * t.plunge_frequency * t.plunge_frequency, 0.0},
                         {0.0, Ia * t.pitch_frequency * t.pitch_frequency}};
  s.structure.C = Matrix::Zero(2, 2);
  s.structure.names = {"plunge", "pitch"};
  s.structure.unit = "m";
  s.structure.mode_units = {"m", "rad"};
}

/// Row outputs of modal-data and typical-section models: one coefficient per mode.
void build_row_outputs(const DocumentReader& r, const AeroelasticSpec& spec, int n,
                       StructuralOutputs& out) {
  const auto row_of = [&](const OutputRowSpec& o) {
    if (static_cast<int>(o.row.size()) != n)
      r.fail(o.key + "/row", "found " + std::to_string(o.row.size()) +
                                 " values, expected one per mode (" + std::to_string(n) + ")");
    return Eigen::Map<const Vector>(o.row.data(), n).transpose().eval();
  };
  if (!spec.sensor_rows.empty()) {
    out.sensor_shapes = Matrix::Zero(static_cast<Eigen::Index>(spec.sensor_rows.size()), n);
    for (std::size_t i = 0; i < spec.sensor_rows.size(); ++i) {
      const OutputRowSpec& o = spec.sensor_rows[i];
      out.sensor_shapes.row(static_cast<Eigen::Index>(i)) = row_of(o);
      out.sensors.push_back({o.name, 0.0, 0.0, o.unit});
    }
  }
  if (!spec.load_rows.empty()) {
    out.load_row_coefficients = Matrix::Zero(static_cast<Eigen::Index>(spec.load_rows.size()), n);
    for (std::size_t i = 0; i < spec.load_rows.size(); ++i) {
      const OutputRowSpec& o = spec.load_rows[i];
      out.load_row_coefficients.row(static_cast<Eigen::Index>(i)) = row_of(o);
      out.load_rows.push_back({o.name, o.unit});
    }
  }
}

void apply_damping(const DocumentReader& r, const AeroelasticSpec& spec, AeroelasticSetup& s) {
  if (!spec.damping_kind) return;
  try {
    s.structure.set_damping(*spec.damping_kind, spec.damping_values);
  } catch (const InputError& e) {  // negative values, coupled M or K
    r.fail("/structure/damping", e.what());
  }
}

/// The rational fit of the GAF table, and the actuators checked against its control columns.
void build_fit(const DocumentReader& r, const AeroelasticSpec& spec, AeroelasticSetup& s) {
  s.fit_options = spec.fit;
  const auto& weights = spec.fit.frequency_weights;
  if (!weights.empty() && weights.size() != s.gaf.k.size())
    r.fail("/fit/frequency_weights", "found " + std::to_string(weights.size()) +
                                         " weights, expected one per k (" +
                                         std::to_string(s.gaf.k.size()) + ")");
  try {
    s.fit = fit_rational(s.gaf, s.fit_options);
  } catch (const InputError& e) {  // lag roots <= 0, a singular fit (too few k), ...
    r.fail("/fit", e.what());
  }
  for (const ActuatorSpec& a : spec.actuators) {
    bool known = false;
    for (const std::string& c : s.fit.control_names) known = known || c == a.surface;
    if (!known)
      r.at("/actuators/" + a.surface)
          .fail("an actuator of '" + a.surface + "'",
                "a control surface of the GAF table: " + Node::one_of(s.fit.control_names));
  }
  s.actuators = spec.actuators;
  s.loops = spec.loops;
}

}  // namespace

bool is_aeroelastic_file(const std::filesystem::path& path) {
  try {
    // Only an explicit `kind: aeroelastic` (docs/file-formats.md, "File kinds").
    return file_kind(path, "") == "aeroelastic";
  } catch (const Error&) {
    return false;
  }
}

AeroelasticSetup build_aeroelastic_setup(const AeroelasticSpec& spec) {
  const DocumentReader r{spec.source};
  AeroelasticSetup s;
  s.name = spec.name;
  s.density = spec.density;
  const UnitSystem& units = spec.units;
  auto finish = [&] {
    s.structure.units = units;
    s.outputs.units = units;
    return s;
  };

  if (spec.aero_source != AeroSource::strip_theory) {
    // Data-driven model (e.g. Nastran QHH with its modes) at one Mach number.
    if (spec.structure_source == StructureSource::modal) build_modal_structure(r, spec, s);
    const GafSet set = spec.aero_source == AeroSource::dlm      ? build_dlm_gafs(r, spec, s)
                       : spec.aero_source == AeroSource::panels ? build_panel_gafs(r, spec, s)
                                                                : read_gaf_source(spec.gaf_file);
    apply_damping(r, spec, s);
    try {
      s.gaf = set.at_mach(spec.mach.value_or(set.min_mach()));
    } catch (const InputError& e) {
      r.fail("/aero/mach", e.what());
    }
    if (s.gaf.num_modes() != s.structure.num_modes())
      r.fail("/aero/gaf", "the GAF table has " + std::to_string(s.gaf.num_modes()) +
                              " modes, the structure " + std::to_string(s.structure.num_modes()));
    s.structure.names = s.gaf.mode_names;
    build_fit(r, spec, s);
    build_row_outputs(r, spec, s.structure.num_modes(), s.outputs);
    return finish();
  }

  const WingStripOptions& w = spec.strips;
  const std::string st = "/aero/strip_theory";
  if (spec.structure_source == StructureSource::typical_section) {
    // One Theodorsen section (weight 1 m: per unit span), as a one-station `strip_theory:` GAF
    // file (models/typical_section/typical_section_gaf.yaml) would give it.
    build_typical_section(spec.section, w.semichord, s);
    apply_damping(r, spec, s);
    StripModel sm;
    sm.reference_semichord = w.semichord;
    sm.stations.push_back({0.0, {w.semichord, w.axis, w.hinge}, 0.0, 1.0});
    sm.modes = {{"plunge", {1.0}, {0.0}, {}}, {"pitch", {0.0}, {1.0}, {}}};
    if (w.hinge < 1.0) sm.controls.push_back({"flap", {0.0}, {0.0}, {1.0}});
    if (w.gust) sm.gusts.push_back("gust");
    try {
      s.gaf = strip_theory_gaf(sm, spec.k);
    } catch (const InputError& e) {
      r.fail(st, e.what());
    }
    s.gaf.source = spec.path.string() + " (Theodorsen typical section)";
    build_fit(r, spec, s);
    build_row_outputs(r, spec, 2, s.outputs);
    return finish();
  }

  // Structure: a beam model file and the modes kept; strip theory over the beam modes.
  BeamFile bf = read_beam_file(spec.beam_file);
  if (spec.beam_modes) bf.selection.count = *spec.beam_modes;
  const BeamMatrices bm = assemble(bf.beam);
  const ModalModel mm = make_modal_model(bm, 0.0, bf.selection);
  s.structure = ModalStructure::from_second_order(mm.model);
  apply_damping(r, spec, s);
  s.gaf = strip_theory_gaf(wing_strip_model(mm, bf.beam.length, w), spec.k);
  s.gaf.source = spec.path.string() + " (Theodorsen strip theory)";
  build_fit(r, spec, s);
  if (spec.has_outputs) {
    try {
      s.outputs =
          wing_structural_outputs(mm, bf.beam, w, spec.k, spec.sensor_points, spec.load_stations);
      s.outputs.frequency_weights = s.fit_options.frequency_weights;
    } catch (const InputError& e) {
      r.fail("/outputs", e.what());
    }
  }
  return finish();
}

AeroelasticSetup read_aeroelastic_file(const std::filesystem::path& path) {
  return build_aeroelastic_setup(read_aeroelastic_spec(path));
}

StateSpace build_aeroelastic_plant(const AeroelasticSetup& setup, const FlightCondition& fc,
                                   const PlantOptions& options) {
  StateSpace plant = build_aeroelastic_model(setup.structure, setup.fit, fc);
  if (options.outputs) plant = add_structural_outputs(plant, setup.outputs, setup.fit, fc);
  if (options.actuators) plant = add_actuators(plant, setup.actuators);
  if (options.loops) plant = close_control_loops(plant, setup.loops);
  return plant;
}

}  // namespace ase
