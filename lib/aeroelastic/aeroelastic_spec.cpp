#include "asekit/aeroelastic/aeroelastic_spec.hpp"

#include <numbers>

#include "asekit/io/document_reader.hpp"
#include "asekit/panel/lifting_surface.hpp"

namespace ase {

namespace {

/// One control-loop element in asekit's controller vocabulary (control/controller_element.hpp):
/// `kind` plus that kind's parameters (k optional, 1 by default; the others required), `tf`
/// with numerator and denominator, `state_space` with A, B, C, D. The spellings of earlier
/// releases (lead_lag zero/pole, notch zeta_zero/zeta_pole, gain `gain`, `ss`) are errors that
/// say how to convert, so an old file cannot silently mean something else.
ControllerElement read_loop_element(const DocumentReader& r, const std::string& q) {
  const Node e = r.at(q);
  if (!e.is_mapping()) e.fail_expected("a mapping {kind, parameters}");
  const std::string kind = e["kind"].text();
  const std::string where = "element";
  if (kind == "tf") {
    e.keys({"kind", "numerator", "denominator"});
    return transfer_function_element(r.numbers(q + "/numerator"), r.numbers(q + "/denominator"),
                                     where);
  }
  if (kind == "state_space" || kind == "ss") {
    if (kind == "ss")
      e["kind"].fail("'ss'", "'state_space' (asekit's controller vocabulary, as ase-tune writes)");
    e.keys({"kind", "A", "B", "C", "D"});
    const auto nx = static_cast<Eigen::Index>(e["A"].size());
    const Node b = e["B"], c = e["C"];
    const auto nu = static_cast<Eigen::Index>(nx > 0 ? b[std::size_t{0}].size()
                                                     : e["D"][std::size_t{0}].size());
    const auto ny = static_cast<Eigen::Index>(nx > 0 ? c.size() : e["D"].size());
    return state_space_element(r.matrix(q + "/A", nx, nx), r.matrix(q + "/B", nx, nu),
                               r.matrix(q + "/C", ny, nx), r.matrix(q + "/D", ny, nu), where);
  }
  ElementKind k{};
  try {
    k = element_kind_from_string(kind);
  } catch (const InputError&) {
    e["kind"].fail_expected(
        "an element kind: gain, lead_lag, washout, first_order, notch, second_order, "
        "state_space or tf");
  }
  const std::vector<std::string> names = element_parameter_names(k);
  const char* hint = nullptr;
  if (k == ElementKind::lead_lag && (e.has("zero") || e.has("pole")))
    hint =
        "lead_lag is k (T1 s + 1) / (T2 s + 1) with T1, T2 in s; the earlier "
        "(s/zero + 1)/(s/pole + 1) is k = 1, T1 = 1/zero, T2 = 1/pole";
  else if (k == ElementKind::notch && (e.has("zeta_zero") || e.has("zeta_pole")))
    hint = "notch takes omega (rad/s), zeta_z and zeta_p (zeta_zero and zeta_pole renamed)";
  else if (e.has("gain"))
    hint = "the gain of an element is `k` (asekit's controller vocabulary, as ase-tune writes)";
  else if (k == ElementKind::first_order && e.has("pole"))
    hint =
        "first_order is k / (tau s + 1) with tau in s; the earlier pole/(s + pole) is "
        "k = 1, tau = 1/pole";
  if (hint) e.fail(hint);
  std::vector<std::string> allowed{"kind"};
  allowed.insert(allowed.end(), names.begin(), names.end());
  e.keys(allowed);
  std::vector<double> theta;
  for (const auto& n : names)
    theta.push_back(n == "k" ? r.number_or(q + "/k", 1.0) : r.number(q + "/" + n));
  try {
    return loop_element(k, theta, where);
  } catch (const InputError& err) {
    r.fail(q, err.what());
  }
}

/// `actuators` (a mapping surface -> {numerator, denominator}; the surfaces are checked against
/// the GAF table by the builder) and `control_loops`.
void read_channels(const DocumentReader& r, AeroelasticSpec& s) {
  if (r.has("/actuators")) {
    const Node a = r.at("/actuators");
    if (!a.is_mapping()) a.fail_expected("a mapping surface -> {numerator, denominator}");
    for (const auto& [surface, spec_node] : a.entries()) {
      const std::string p = "/actuators/" + surface;
      spec_node.keys({"numerator", "denominator"});
      ActuatorSpec spec{surface, r.numbers(p + "/numerator"), r.numbers(p + "/denominator")};
      try {
        (void)actuator_model(spec);  // validates the transfer function
      } catch (const InputError& e) {
        r.fail(p, e.what());
      }
      s.actuators.push_back(spec);
    }
  }
  if (r.has("/control_loops")) {
    if (!r.at("/control_loops").is_list())
      r.at("/control_loops").fail_expected("a list of {name, from, to, elements}");
    for (std::size_t i = 0; i < r.at("/control_loops").size(); ++i) {
      const std::string p = "/control_loops/" + std::to_string(i);
      r.keys(p, {"name", "from", "to", "elements"});
      // `from` and `to` name one signal or a list of signals (a MIMO loop).
      auto signal_names = [&](const std::string& key) {
        return r.at(p + key).is_list() ? r.names(p + key)
                                       : std::vector<std::string>{r.text(p + key)};
      };
      ControlLoop loop{r.text(p + "/name"), signal_names("/from"), signal_names("/to"), {}};
      const Node el = r.at(p + "/elements");
      if (!el.is_list() || el.size() == 0) el.fail_expected("a non-empty list of elements");
      for (std::size_t j = 0; j < el.size(); ++j)
        loop.elements.push_back(read_loop_element(r, p + "/elements/" + std::to_string(j)));
      try {
        (void)control_loop_model(loop);  // the widths of the chain
      } catch (const InputError& err) {
        r.fail(p, err.what());
      }
      s.loops.push_back(std::move(loop));
    }
  }
  for (const char* list : {"/outputs/sensors", "/outputs/loads"})
    if (r.has(list) && !r.at(list).is_list()) r.at(list).fail_expected("a list of {name, y, ...}");
}

/// `structure: modal:` {file: CSV with columns generalized_mass and radians_per_s (a Nastran
/// modes table), or mass: [...] and frequencies: [...] (rad/s) or frequencies_hz: [...]}, or
/// the coupled matrices.
void read_modal_structure(const DocumentReader& r, AeroelasticSpec& s) {
  const std::string p = "/structure/modal";
  r.keys(p, {"unit", "mass_matrix", "stiffness_matrix", "damping_matrix", "file", "mass",
             "frequencies", "frequencies_hz"});
  ModalStructureSpec& m = s.modal;
  m.unit = r.has(p + "/unit") ? r.text(p + "/unit") : "";
  if (r.has(p + "/mass_matrix")) {
    // Coupled generalized matrices (e.g. an FE model reduced to a few non-normal coordinates).
    const auto n = static_cast<Eigen::Index>(r.at(p + "/mass_matrix").size());
    if (n < 1) r.fail(p + "/mass_matrix", "expected a square matrix (list of rows)");
    m.mass_matrix = r.matrix(p + "/mass_matrix", n, n);
    m.stiffness_matrix = r.matrix(p + "/stiffness_matrix", n, n);
    m.damping_matrix =
        r.has(p + "/damping_matrix") ? r.matrix(p + "/damping_matrix", n, n) : Matrix::Zero(n, n);
    return;
  }
  if (r.has(p + "/file")) {
    m.table = s.path.parent_path() / r.text(p + "/file");
    return;
  }
  m.mass = r.numbers(p + "/mass");
  if (r.has(p + "/frequencies_hz")) {
    for (double f : r.numbers(p + "/frequencies_hz"))
      m.frequencies.push_back(2.0 * std::numbers::pi * f);
  } else {
    m.frequencies = r.numbers(p + "/frequencies");
  }
}

/// `structure: typical_section:`, with the mass from `mass` (kg/m) or `mass_ratio`
/// mu = m / (pi rho b^2) at the file's density.
void read_typical_section(const DocumentReader& r, AeroelasticSpec& s) {
  const std::string p = "/structure/typical_section";
  r.keys(p, {"static_unbalance", "radius_of_gyration", "mass", "mass_ratio", "pitch_frequency",
             "pitch_frequency_hz", "plunge_frequency", "frequency_ratio"});
  TypicalSectionSpec& t = s.section;
  const double b = s.strips.semichord;
  t.static_unbalance = r.number(p + "/static_unbalance");
  t.radius_of_gyration = r.number(p + "/radius_of_gyration");
  if (!(t.radius_of_gyration > 0.0))
    r.fail(p + "/radius_of_gyration", "expected r_alpha > 0 (semichords)");
  if (r.has(p + "/mass") == r.has(p + "/mass_ratio"))
    r.fail(p, "give one of `mass` (per unit span) and `mass_ratio` (m / (pi rho b^2))");
  t.mass = r.has(p + "/mass") ? r.number(p + "/mass")
                              : r.number(p + "/mass_ratio") * std::numbers::pi * s.density * b * b;
  if (!(t.mass > 0.0)) r.fail(p, "found mass " + format_double(t.mass) + ", expected > 0");
  t.pitch_frequency = r.has(p + "/pitch_frequency_hz")
                          ? 2.0 * std::numbers::pi * r.number(p + "/pitch_frequency_hz")
                          : r.number(p + "/pitch_frequency");
  if (r.has(p + "/plunge_frequency") == r.has(p + "/frequency_ratio"))
    r.fail(p, "give one of `plunge_frequency` (rad/s) and `frequency_ratio` (omega_h/omega_a)");
  t.plunge_frequency = r.has(p + "/plunge_frequency")
                           ? r.number(p + "/plunge_frequency")
                           : r.number(p + "/frequency_ratio") * t.pitch_frequency;
  if (!(t.pitch_frequency > 0.0) || !(t.plunge_frequency >= 0.0))
    r.fail(p, "found omega_a " + format_double(t.pitch_frequency) + ", omega_h " +
                  format_double(t.plunge_frequency) + " rad/s; expected omega_a > 0, omega_h >= 0");
}

/// Sensor and load outputs as rows over the modal coordinates (models without mode shapes):
/// sensors {name, row: [phi_1..phi_n], unit}, loads {name, row: [S_1..S_n], unit}. The row
/// lengths are checked by the builder, which knows the number of modes.
void read_row_outputs(const DocumentReader& r, AeroelasticSpec& s) {
  const auto row_of = [&](const std::string& p) {
    if (r.has(p + "/y") || r.has(p + "/x"))
      r.fail(p,
             "`y`/`x` stations need a beam structure (structure: file:); give `row:`, the "
             "coefficient of each modal coordinate");
    return r.numbers(p + "/row");
  };
  if (r.has("/outputs/sensors"))
    for (std::size_t i = 0; i < r.at("/outputs/sensors").size(); ++i) {
      const std::string p = "/outputs/sensors/" + std::to_string(i);
      r.keys(p, {"name", "row", "unit", "y", "x"});  // y, x: the message of row_of
      const std::vector<double> row = row_of(p);
      s.sensor_rows.push_back(
          {r.text(p + "/name"), row, r.has(p + "/unit") ? r.text(p + "/unit") : "", p});
    }
  if (r.has("/outputs/loads"))
    for (std::size_t i = 0; i < r.at("/outputs/loads").size(); ++i) {
      const std::string p = "/outputs/loads/" + std::to_string(i);
      r.keys(p, {"name", "row", "unit", "method", "y"});  // y: the message of row_of
      if (r.has(p + "/method") && r.text(p + "/method") != "modal_displacement")
        r.fail(p + "/method", "found `" + r.text(p + "/method") +
                                  "`, expected modal_displacement (force summation needs a beam "
                                  "structure)");
      const std::vector<double> row = row_of(p);
      s.load_rows.push_back({r.text(p + "/name"), row, r.text(p + "/unit"), p});
    }
}

/// Sensors at span and chord stations and load stations of a beam structure.
void read_station_outputs(const DocumentReader& r, AeroelasticSpec& s) {
  if (r.has("/outputs/sensors"))
    for (std::size_t i = 0; i < r.at("/outputs/sensors").size(); ++i) {
      const std::string p = "/outputs/sensors/" + std::to_string(i);
      r.keys(p, {"name", "y", "x", "row"});  // row: the message below
      if (r.has(p + "/row"))
        r.fail(p + "/row",
               "a beam model's sensors are given by `y` and `x` (rows are for "
               "modal-data and typical-section structures)");
      s.sensor_points.push_back(
          {r.text(p + "/name"), r.number(p + "/y"), r.number_or(p + "/x", 0.0), ""});
    }
  if (r.has("/outputs/loads"))
    for (std::size_t i = 0; i < r.at("/outputs/loads").size(); ++i) {
      const std::string p = "/outputs/loads/" + std::to_string(i);
      r.keys(p, {"name", "y", "method"});
      LoadStation l{r.text(p + "/name"), r.number(p + "/y"), LoadMethod::force_summation};
      try {
        if (r.has(p + "/method")) l.method = load_method_from_string(r.text(p + "/method"));
      } catch (const InputError& e) {
        r.fail(p + "/method", e.what());
      }
      s.load_stations.push_back(l);
    }
}

void read_damping(const DocumentReader& r, AeroelasticSpec& s) {
  if (!r.has("/structure/damping")) return;
  const std::string kind = r.text("/structure/damping/kind");
  if (kind == "viscous")
    s.damping_kind = DampingKind::viscous;
  else if (kind == "structural")
    s.damping_kind = DampingKind::structural;
  else if (kind == "none")
    s.damping_kind = DampingKind::none;
  else
    r.fail("/structure/damping/kind", "found '" + kind + "', expected viscous | structural | none");
  s.damping_values = r.numbers("/structure/damping/values");
}

void read_fit(const DocumentReader& r, FitOptions& fo) {
  if (r.has("/fit/method"))
    fo.method = r.at("/fit/method")
                    .choice<FitMethod>({{"roger", FitMethod::roger},
                                        {"minstate", FitMethod::minimum_state},
                                        {"minimum_state", FitMethod::minimum_state}});
  if (r.has("/fit/lags")) fo.lags = r.numbers("/fit/lags");
  fo.num_lags = r.integer_or("/fit/num_lags", fo.num_lags, 0, 100);
  if (r.has("/fit/lag_rule")) {
    const std::string rule = r.text("/fit/lag_rule");
    if (rule == "karpel")
      fo.lag_rule = FitOptions::LagRule::karpel;
    else if (rule != "roger")
      r.fail("/fit/lag_rule", "found '" + rule + "', expected roger | karpel");
  }
  if (r.has("/fit/gust_lags")) fo.gust_lags = r.numbers("/fit/gust_lags");
  if (r.has("/fit/a2")) fo.use_a2 = r.flag("/fit/a2");
  if (r.has("/fit/exact_at_k")) fo.exact_at_k = r.number("/fit/exact_at_k");
  if (r.has("/fit/frequency_weights")) {
    fo.frequency_weights = r.numbers("/fit/frequency_weights");
    for (double v : fo.frequency_weights)
      if (!(v >= 0.0)) r.fail("/fit/frequency_weights", "expected weights >= 0");
  }
}

/// `aero: {panels: {...}, modes: {points, shapes}, mach, k}` (docs/panel.md, "Panels in YAML"):
/// the doublet-lattice model without a deck, as ISAC's DLAT input gives it, and the modes'
/// frequencies and generalized masses as a ModeShapes (the structure of the modes file form).
void read_panel_model(const DocumentReader& r, PanelSpec& out) {
  ModeShapes& shapes = out.shapes;
  const std::string p = "/aero/panels", m = "/aero/modes";
  r.keys(p, {"reference_chord", "symmetry", "gust_x0", "surfaces", "controls"});
  const double cref = r.number(p + "/reference_chord");
  if (!(cref > 0.0)) r.fail(p + "/reference_chord", "expected c_ref > 0 (k = omega c_ref / 2V)");
  const Symmetry sym = r.has(p + "/symmetry")
                           ? r.at(p + "/symmetry")
                                 .choice<Symmetry>({{"none", Symmetry::none},
                                                    {"symmetric", Symmetry::symmetric},
                                                    {"antisymmetric", Symmetry::antisymmetric}})
                           : Symmetry::none;
  if (!r.has(m) || !r.at(m).is_mapping())
    r.fail(m,
           "with `panels:` the mode shapes at points: {points: [[x, y, z], ...], shapes: [...]}");
  r.keys(m, {"points", "shapes"});
  PointModes pm;
  const Matrix pts = r.at(m + "/points").matrix();
  if (pts.rows() < 3 || pts.cols() != 3)
    r.fail(m + "/points", "expected a list of at least three points [x, y, z]");
  pm.points = pts;
  const auto np = static_cast<std::size_t>(pts.rows());
  const Node shapes_node = r.at(m + "/shapes");
  if (!shapes_node.is_list() || shapes_node.size() == 0)
    shapes_node.fail_expected("a list of {name, frequency_hz, generalized_mass, z[, x, y]}");
  shapes.source = r.at(m).ref().where();
  for (std::size_t k = 0; k < shapes_node.size(); ++k) {
    const std::string q = m + "/shapes/" + std::to_string(k);
    r.keys(q, {"name", "frequency_hz", "generalized_mass", "x", "y", "z"});
    pm.names.push_back(r.has(q + "/name") ? r.text(q + "/name") : "mode" + std::to_string(k + 1));
    ModeShapes::Mode mode;
    mode.id = static_cast<int>(k + 1);
    mode.frequency_hz = r.number(q + "/frequency_hz");
    mode.generalized_mass = r.number(q + "/generalized_mass");
    shapes.modes.push_back(mode);
    Eigen::MatrixX3d t = Eigen::MatrixX3d::Zero(pts.rows(), 3);
    for (int c = 0; c < 3; ++c) {
      const std::string key = q + "/" + std::string(1, "xyz"[c]);
      if (!r.has(key)) {
        if (c == 2) r.fail(key, "the z translations of the mode at the points");
        continue;
      }
      const std::vector<double> v = r.numbers(key);
      if (v.size() != np)
        r.fail(key, "found " + std::to_string(v.size()) + " values, expected one per point (" +
                        std::to_string(np) + ")");
      for (std::size_t i = 0; i < np; ++i) t(static_cast<Eigen::Index>(i), c) = v[i];
    }
    pm.translations.push_back(t);
  }
  const Node list = r.at(p + "/surfaces");
  if (!list.is_list() || list.size() == 0)
    list.fail_expected("a list of panels {root_leading_edge, tip_leading_edge, root_chord, ...}");
  auto point = [&](const std::string& key) {
    const std::vector<double> v = r.numbers(key);
    if (v.size() != 3)
      r.fail(key, "found " + std::to_string(v.size()) + " numbers, expected [x, y, z]");
    return Vector3(v[0], v[1], v[2]);
  };
  std::vector<LiftingPanel> panels;
  std::vector<std::vector<int>> panel_points;
  int next_id = 1;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string q = p + "/surfaces/" + std::to_string(i);
    r.keys(q,
           {"name", "root_leading_edge", "tip_leading_edge", "root_chord", "tip_chord",
            "span_boxes", "chord_boxes", "span_divisions", "chord_divisions", "group", "points"});
    LiftingPanel lp;
    lp.name = r.has(q + "/name") ? r.text(q + "/name") : "surface " + std::to_string(i + 1);
    lp.root_leading_edge = point(q + "/root_leading_edge");
    lp.tip_leading_edge = point(q + "/tip_leading_edge");
    lp.root_chord = r.number(q + "/root_chord");
    lp.tip_chord = r.number_or(q + "/tip_chord", lp.root_chord);
    for (const char* dir : {"span", "chord"}) {
      const std::string boxes = q + "/" + dir + "_boxes", div = q + "/" + dir + "_divisions";
      if (r.has(boxes) == r.has(div))
        r.fail(q, std::string("give ") + dir + "_boxes or " + dir + "_divisions");
      std::vector<double> d;
      try {
        d = r.has(div) ? r.numbers(div) : uniform_divisions(r.at(boxes).integer(1, 10000));
      } catch (const InputError& e) {
        r.fail(r.has(div) ? div : boxes, e.what());
      }
      (std::string(dir) == "span" ? lp.span_divisions : lp.chord_divisions) = d;
    }
    lp.group = r.integer_or(q + "/group", 1, 0, 1000000);
    lp.first_box_id = next_id;
    next_id += (static_cast<int>(lp.span_divisions.size()) - 1) *
               (static_cast<int>(lp.chord_divisions.size()) - 1);
    std::vector<int> use;
    if (r.has(q + "/points"))
      for (const Node& n : r.at(q + "/points").items())
        use.push_back(n.integer(1, static_cast<int>(np)) - 1);
    panels.push_back(std::move(lp));
    panel_points.push_back(std::move(use));
  }
  std::vector<ControlSurface> controls;
  if (r.has(p + "/controls")) {
    const Node cl = r.at(p + "/controls");
    if (!cl.is_list()) cl.fail_expected("a list of {name, hinge_point, hinge_axis, boxes}");
    for (std::size_t i = 0; i < cl.size(); ++i) {
      const std::string q = p + "/controls/" + std::to_string(i);
      r.keys(q, {"name", "hinge_point", "hinge_axis", "boxes", "effectiveness"});
      ControlSurface c;
      c.name = r.text(q + "/name");
      c.hinge_point = point(q + "/hinge_point");
      c.hinge_axis = point(q + "/hinge_axis");
      c.effectiveness = r.number_or(q + "/effectiveness", 1.0);
      const Node boxes = r.at(q + "/boxes");
      if (!boxes.is_list()) boxes.fail_expected("a list of box ids or [first, last] ranges");
      for (const Node& n : boxes.items()) {
        if (!n.is_list()) {
          c.box_ids.push_back(n.integer(1, next_id - 1));
          continue;
        }
        if (n.size() != 2) n.fail_expected("a range [first, last] of box ids");
        const int lo = n[0].integer(1, next_id - 1), hi = n[1].integer(lo, next_id - 1);
        for (int id = lo; id <= hi; ++id) c.box_ids.push_back(id);
      }
      controls.push_back(std::move(c));
    }
  }
  out.panels = std::move(panels);
  out.panel_points = std::move(panel_points);
  out.controls = std::move(controls);
  out.modes = std::move(pm);
  out.symmetry = sym;
  out.reference_chord = cref;
  out.gust_x0 = r.number_or(p + "/gust_x0", 0.0);
}

}  // namespace

AeroelasticSpec read_aeroelastic_spec(const std::filesystem::path& path) {
  const DocumentReader r{Document::load(path)};
  r.doc.require_kind("aeroelastic", "an aeroelastic model file");
  r.keys("/", {"asekit", "kind", "name", "units", "density", "structure", "aero", "fit",
               "actuators", "outputs", "control_loops"});
  r.keys("/structure", {"file", "modes", "modal", "typical_section", "damping"});
  r.keys("/structure/damping", {"kind", "values"});
  r.keys("/aero", {"gaf", "mach", "strip_theory", "k", "dlm", "modes", "panels"});
  r.keys("/aero/strip_theory", {"semichord", "axis", "hinge", "gust", "strips", "flap"});
  r.keys("/fit", {"method", "lags", "num_lags", "lag_rule", "gust_lags", "a2", "exact_at_k",
                  "frequency_weights"});
  AeroelasticSpec s{r.doc};
  s.path = path;
  const std::filesystem::path dir = path.parent_path();
  s.name = r.has("/name") ? r.text("/name") : path.stem().string();
  if (r.has("/units") && !UnitSystem::from_name(r.text("/units"), s.units))
    r.fail("/units", "found `" + r.text("/units") + "`, expected SI, in-lbf-s or ft-lbf-s");
  s.density = r.number_or("/density", 1.225);
  if (!(s.density > 0.0)) r.fail("/density", "expected a density > 0 (" + s.units.density + ")");
  if (r.has("/aero/mach")) s.mach = r.number("/aero/mach");

  if (r.has("/outputs") && !r.at("/outputs").is_mapping())
    r.at("/outputs").fail_expected("a mapping with `sensors` and/or `loads` lists");
  r.keys("/outputs", {"sensors", "loads"});
  s.has_outputs = r.has("/outputs");

  if (r.has("/structure/modal") || r.has("/aero/dlm") || r.has("/aero/panels")) {
    // Data-driven model (e.g. Nastran QHH with its modes): modal masses and frequencies, the
    // GAF table from a GAF source file, or by the doublet lattice, at one Mach number.
    if (r.has("/structure/modal")) {
      s.structure_source = StructureSource::modal;
      read_modal_structure(r, s);
    } else {
      s.structure_source = StructureSource::mode_shapes;
    }
    if (r.has("/aero/panels")) {
      if (r.has("/aero/dlm")) r.fail("/aero/panels", "give `panels:` or `dlm:` (a deck), not both");
      s.aero_source = AeroSource::panels;
      read_panel_model(r, s.panel);
      if (!r.has("/aero/k")) r.fail("/aero/k", "the reduced frequencies k = omega c_ref / (2V)");
      s.k = r.k_list("/aero/k");
    } else if (r.has("/aero/dlm")) {
      s.aero_source = AeroSource::dlm;
      if (!r.has("/aero/modes"))
        r.fail("/aero/modes", "a doublet-lattice source (`aero: dlm:`) needs the mode shapes file");
      s.dlm_deck = dir / r.text("/aero/dlm");
      s.dlm_modes = dir / r.text("/aero/modes");
      if (r.has("/aero/k")) s.k = r.k_list("/aero/k");
    } else {
      s.aero_source = AeroSource::gaf_file;
      if (!r.has("/aero/gaf"))
        r.fail("/aero/gaf", "a modal-data structure needs a GAF source file");
      s.gaf_file = dir / r.text("/aero/gaf");
    }
    read_damping(r, s);
    read_fit(r, s.fit);
    read_channels(r, s);
    read_row_outputs(r, s);
    return s;
  }

  // Strip-theory settings (beam wing and typical section).
  const std::string st = "/aero/strip_theory";
  s.aero_source = AeroSource::strip_theory;
  s.strips.semichord = r.number(st + "/semichord");
  s.strips.axis = r.number(st + "/axis");
  s.strips.hinge = r.number_or(st + "/hinge", 1.0);
  s.strips.gust = r.has(st + "/gust") && r.flag(st + "/gust");
  s.k = r.k_list("/aero/k");

  if (r.has("/structure/typical_section")) {
    s.structure_source = StructureSource::typical_section;
    read_typical_section(r, s);
    read_damping(r, s);
    read_fit(r, s.fit);
    read_channels(r, s);
    read_row_outputs(r, s);
    return s;
  }

  s.structure_source = StructureSource::beam_file;
  s.beam_file = dir / r.text("/structure/file");
  if (r.has("/structure/modes")) s.beam_modes = r.at("/structure/modes").integer(1, 10000);
  read_damping(r, s);
  s.strips.strips = r.integer_or(st + "/strips", 40, 1, 100000);
  if (r.has(st + "/flap")) {
    const std::vector<double> f = r.numbers(st + "/flap");
    if (f.size() != 2 || !(f[1] > f[0])) r.fail(st + "/flap", "expected [start, end] in m");
    s.strips.flap_start = f[0];
    s.strips.flap_end = f[1];
  }
  read_fit(r, s.fit);
  read_channels(r, s);
  read_station_outputs(r, s);
  return s;
}

}  // namespace ase
