#include "asekit/aeroelastic/aeroelastic_file.hpp"

#include <cmath>
#include <numbers>

#include "asekit/aero/detail/document_reader.hpp"
#include "asekit/aero/gaf_file.hpp"
#include "asekit/aero/strip_theory.hpp"
#include "asekit/aeroelastic/wing_strips.hpp"
#include "asekit/io/csv_table.hpp"
#include "asekit/io/mode_shapes.hpp"
#include "asekit/panel/nastran_aero_model.hpp"
#include "asekit/structure/beam_assembly.hpp"
#include "asekit/structure/beam_file.hpp"

namespace ase {

namespace {
/// One control-loop element in asekit's controller vocabulary (control/controller_element.hpp):
/// `kind` plus that kind's parameters (k optional, 1 by default; the others required), `tf`
/// with numerator and denominator, `state_space` with A, B, C, D. The spellings of earlier
/// releases (lead_lag zero/pole, notch zeta_zero/zeta_pole, gain `gain`, `ss`) are errors that
/// say how to convert, so an old file cannot silently mean something else.
ControllerElement read_loop_element(const detail::Reader& r, const std::string& q) {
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
    const auto nu = static_cast<Eigen::Index>(nx > 0 ? b[std::size_t{0}].size() : e["D"][std::size_t{0}].size());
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
    hint = "lead_lag is k (T1 s + 1) / (T2 s + 1) with T1, T2 in s; the earlier "
           "(s/zero + 1)/(s/pole + 1) is k = 1, T1 = 1/zero, T2 = 1/pole";
  else if (k == ElementKind::notch && (e.has("zeta_zero") || e.has("zeta_pole")))
    hint = "notch takes omega (rad/s), zeta_z and zeta_p (zeta_zero and zeta_pole renamed)";
  else if (e.has("gain"))
    hint = "the gain of an element is `k` (asekit's controller vocabulary, as ase-tune writes)";
  else if (k == ElementKind::first_order && e.has("pole"))
    hint = "first_order is k / (tau s + 1) with tau in s; the earlier pole/(s + pole) is "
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
/// Reads `actuators` (a mapping surface -> {numerator, denominator}); the outputs are read by
/// the caller, which has the mode shapes; here only their layout is checked.
void read_channels(const detail::Reader& r, AeroelasticSetup& s) {
  if (r.has("/actuators")) {
    const Node a = r.at("/actuators");
    if (!a.is_mapping()) a.fail_expected("a mapping surface -> {numerator, denominator}");
    for (const auto& [surface, spec_node] : a.entries()) {
      const std::string p = "/actuators/" + surface;
      bool known = false;
      for (const std::string& c : s.fit.control_names) known = known || c == surface;
      if (!known)
        spec_node.fail("an actuator of '" + surface + "'",
                       "a control surface of the GAF table: " + Node::one_of(s.fit.control_names));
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
  if (r.has("/outputs") && !r.at("/outputs").is_mapping())
    r.at("/outputs").fail_expected("a mapping with `sensors` and/or `loads` lists");
  r.keys("/outputs", {"sensors", "loads"});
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
/// modes table), or mass: [...] and frequencies: [...] (rad/s) or frequencies_hz: [...]};
/// diagonal modal mass and stiffness m_i omega_i^2, no damping unless `damping:` is given.
void read_modal_structure(const detail::Reader& r, const std::filesystem::path& dir,
                          AeroelasticSetup& s) {
  const std::string p = "/structure/modal";
  r.keys(p, {"unit", "mass_matrix", "stiffness_matrix", "damping_matrix", "file", "mass",
             "frequencies", "frequencies_hz"});
  s.structure.unit = r.has(p + "/unit") ? r.text(p + "/unit") : "";
  if (r.has(p + "/mass_matrix")) {
    // Coupled generalized matrices (e.g. an FE model reduced to a few non-normal coordinates).
    const auto n = static_cast<Eigen::Index>(r.at(p + "/mass_matrix").size());
    if (n < 1) r.fail(p + "/mass_matrix", "expected a square matrix (list of rows)");
    s.structure.M = r.matrix(p + "/mass_matrix", n, n);
    s.structure.K = r.matrix(p + "/stiffness_matrix", n, n);
    s.structure.C =
        r.has(p + "/damping_matrix") ? r.matrix(p + "/damping_matrix", n, n) : Matrix::Zero(n, n);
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
  std::vector<double> mass, omega;
  if (r.has(p + "/file")) {
    const CsvTable t = read_csv_table(dir / r.text(p + "/file"));
    const std::size_t cm = t.column("generalized_mass"), cw = t.column("radians_per_s");
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      mass.push_back(t.number(i, cm));
      omega.push_back(t.number(i, cw));
    }
  } else {
    mass = r.numbers(p + "/mass");
    if (r.has(p + "/frequencies_hz")) {
      for (double f : r.numbers(p + "/frequencies_hz")) omega.push_back(2.0 * std::numbers::pi * f);
    } else {
      omega = r.numbers(p + "/frequencies");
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

/// `aero: {dlm: deck.bdf, modes: modes.f06[, k: [...]]}` (docs/panel.md): the GAF set by the
/// doublet-lattice method at the Mach of `/aero/mach` (the deck's MKAERO pairs at that Mach, or
/// its k list with `k:`; every deck pair without `mach:`). Without `structure: modal:` the
/// structure is the modes file's: M = diag(generalized mass), K = diag(m (2 pi f)^2).
GafSet read_dlm_source(const detail::Reader& r, const std::filesystem::path& dir,
                       bool structure_from_modes, AeroelasticSetup& s) {
  if (!r.has("/aero/modes"))
    r.fail("/aero/modes", "a doublet-lattice source (`aero: dlm:`) needs the mode shapes file");
  NastranAeroModel aero;
  ModeShapes modes;
  try {
    aero = read_nastran_aero_model(dir / r.text("/aero/dlm"));
  } catch (const InputError& e) {
    r.fail("/aero/dlm", e.what());
  }
  try {
    modes = read_mode_shapes(dir / r.text("/aero/modes"));
  } catch (const InputError& e) {
    r.fail("/aero/modes", e.what());
  }
  std::vector<MachK> pairs;
  if (r.has("/aero/k")) {
    pairs = mkaero_pairs({r.number_or("/aero/mach", 0.0)}, r.numbers("/aero/k"));
  } else {
    for (const MachK& p : aero.mach_k)
      if (!r.has("/aero/mach") || p.mach == r.number("/aero/mach")) pairs.push_back(p);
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
  if (!structure_from_modes) return set;
  const int n = modes.num_modes();
  s.structure.M = Matrix::Zero(n, n);
  s.structure.C = Matrix::Zero(n, n);
  s.structure.K = Matrix::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const auto& m = modes.modes[static_cast<std::size_t>(i)];
    const double w = 2.0 * std::numbers::pi * m.frequency_hz;
    if (!(m.generalized_mass > 0.0))
      r.fail("/aero/modes", modes.source + ": mode " + std::to_string(m.id) +
                                " has generalized mass " + format_double(m.generalized_mass) +
                                ", expected > 0");
    s.structure.M(i, i) = m.generalized_mass;
    s.structure.K(i, i) = m.generalized_mass * w * w;
    s.structure.names.push_back("mode" + std::to_string(m.id));
  }
  return set;
}

/// `structure: typical_section:` the pitch-plunge airfoil per unit span, coordinates plunge w
/// (m, up) and pitch theta (rad, nose up) about the elastic axis (a, b of aero/strip_theory):
/// M = [m, -m x_a b; -m x_a b, m r_a^2 b^2], K = diag(m omega_h^2, m r_a^2 b^2 omega_a^2). The
/// minus sign: the c.g. x_a b aft of the axis moves DOWN by x_a b theta when the nose pitches up.
/// Mass from `mass` (kg/m) or `mass_ratio` mu = m / (pi rho b^2) at the file's density.
void read_typical_section(const detail::Reader& r, double b, double rho, AeroelasticSetup& s) {
  const std::string p = "/structure/typical_section";
  r.keys(p, {"static_unbalance", "radius_of_gyration", "mass", "mass_ratio", "pitch_frequency",
             "pitch_frequency_hz", "plunge_frequency", "frequency_ratio"});
  const double xa = r.number(p + "/static_unbalance");
  const double ra = r.number(p + "/radius_of_gyration");
  if (!(ra > 0.0)) r.fail(p + "/radius_of_gyration", "expected r_alpha > 0 (semichords)");
  double m = 0.0;
  if (r.has(p + "/mass") == r.has(p + "/mass_ratio"))
    r.fail(p, "give one of `mass` (per unit span) and `mass_ratio` (m / (pi rho b^2))");
  if (r.has(p + "/mass")) {
    m = r.number(p + "/mass");
  } else {
    m = r.number(p + "/mass_ratio") * std::numbers::pi * rho * b * b;
  }
  if (!(m > 0.0)) r.fail(p, "found mass " + format_double(m) + ", expected > 0");
  const double wa = r.has(p + "/pitch_frequency_hz")
                        ? 2.0 * std::numbers::pi * r.number(p + "/pitch_frequency_hz")
                        : r.number(p + "/pitch_frequency");
  if (r.has(p + "/plunge_frequency") == r.has(p + "/frequency_ratio"))
    r.fail(p, "give one of `plunge_frequency` (rad/s) and `frequency_ratio` (omega_h/omega_a)");
  const double wh = r.has(p + "/plunge_frequency") ? r.number(p + "/plunge_frequency")
                                                   : r.number(p + "/frequency_ratio") * wa;
  if (!(wa > 0.0) || !(wh >= 0.0))
    r.fail(p, "found omega_a " + format_double(wa) + ", omega_h " + format_double(wh) +
                  " rad/s; expected omega_a > 0, omega_h >= 0");
  const double Ia = m * ra * ra * b * b;
  s.structure.M = Matrix{{m, -m * xa * b}, {-m * xa * b, Ia}};
  s.structure.K = Matrix{{m * wh * wh, 0.0}, {0.0, Ia * wa * wa}};
  s.structure.C = Matrix::Zero(2, 2);
  s.structure.names = {"plunge", "pitch"};
  s.structure.unit = "m";
  s.structure.mode_units = {"m", "rad"};
}

/// Sensor and load outputs as rows over the modal coordinates (models without mode shapes):
/// sensors {name, row: [phi_1..phi_n], unit}, loads {name, row: [S_1..S_n], unit}.
void read_row_outputs(const detail::Reader& r, int n, StructuralOutputs& out) {
  const auto row_of = [&](const std::string& p) {
    if (r.has(p + "/y") || r.has(p + "/x"))
      r.fail(p,
             "`y`/`x` stations need a beam structure (structure: file:); give `row:`, the "
             "coefficient of each modal coordinate");
    const std::vector<double> v = r.numbers(p + "/row");
    if (static_cast<int>(v.size()) != n)
      r.fail(p + "/row", "found " + std::to_string(v.size()) + " values, expected one per mode (" +
                             std::to_string(n) + ")");
    return Eigen::Map<const Vector>(v.data(), n).transpose().eval();
  };
  if (r.has("/outputs/sensors")) {
    const auto ns = static_cast<Eigen::Index>(r.at("/outputs/sensors").size());
    out.sensor_shapes = Matrix::Zero(ns, n);
    for (Eigen::Index i = 0; i < ns; ++i) {
      const std::string p = "/outputs/sensors/" + std::to_string(i);
      r.keys(p, {"name", "row", "unit", "y", "x"});  // y, x: the message below
      out.sensor_shapes.row(i) = row_of(p);
      out.sensors.push_back(
          {r.text(p + "/name"), 0.0, 0.0, r.has(p + "/unit") ? r.text(p + "/unit") : ""});
    }
  }
  if (r.has("/outputs/loads")) {
    const auto nl = static_cast<Eigen::Index>(r.at("/outputs/loads").size());
    out.load_row_coefficients = Matrix::Zero(nl, n);
    for (Eigen::Index i = 0; i < nl; ++i) {
      const std::string p = "/outputs/loads/" + std::to_string(i);
      r.keys(p, {"name", "row", "unit", "method", "y"});  // y: the message of row_of
      if (r.has(p + "/method") && r.text(p + "/method") != "modal_displacement")
        r.fail(p + "/method", "found `" + r.text(p + "/method") +
                                  "`, expected modal_displacement (force summation needs a beam "
                                  "structure)");
      out.load_row_coefficients.row(i) = row_of(p);
      out.load_rows.push_back({r.text(p + "/name"), r.text(p + "/unit")});
    }
  }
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

AeroelasticSetup read_aeroelastic_file(const std::filesystem::path& path) {
  const detail::Reader r{Document::load(path)};
  r.doc.require_kind("aeroelastic", "an aeroelastic model file");
  r.keys("/", {"asekit", "kind", "name", "units", "density", "structure", "aero", "fit",
               "actuators", "outputs", "control_loops"});
  r.keys("/structure", {"file", "modes", "modal", "typical_section", "damping"});
  r.keys("/structure/damping", {"kind", "values"});
  r.keys("/aero", {"gaf", "mach", "strip_theory", "k", "dlm", "modes"});
  r.keys("/aero/strip_theory", {"semichord", "axis", "hinge", "gust", "strips", "flap"});
  r.keys("/fit", {"method", "lags", "num_lags", "lag_rule", "gust_lags", "a2", "exact_at_k",
                  "frequency_weights"});
  AeroelasticSetup s;
  s.name = r.has("/name") ? r.text("/name") : path.stem().string();
  UnitSystem units;
  if (r.has("/units") && !UnitSystem::from_name(r.text("/units"), units))
    r.fail("/units", "found `" + r.text("/units") + "`, expected SI, in-lbf-s or ft-lbf-s");
  s.density = r.number_or("/density", 1.225);
  if (!(s.density > 0.0)) r.fail("/density", "expected a density > 0 (" + units.density + ")");

  auto read_damping = [&] {
    if (r.has("/structure/damping")) {
      const std::string kind = r.text("/structure/damping/kind");
      DampingKind dk = DampingKind::none;
      if (kind == "viscous")
        dk = DampingKind::viscous;
      else if (kind == "structural")
        dk = DampingKind::structural;
      else if (kind != "none")
        r.fail("/structure/damping/kind",
               "found '" + kind + "', expected viscous | structural | none");
      try {
        s.structure.set_damping(dk, r.numbers("/structure/damping/values"));
      } catch (const InputError& e) {  // negative values, coupled M or K
        r.fail("/structure/damping", e.what());
      }
    }
  };
  auto read_fit = [&] {
    FitOptions& fo = s.fit_options;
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
      if (fo.frequency_weights.size() != s.gaf.k.size())
        r.fail("/fit/frequency_weights", "found " + std::to_string(fo.frequency_weights.size()) +
                                             " weights, expected one per k (" +
                                             std::to_string(s.gaf.k.size()) + ")");
      for (double v : fo.frequency_weights)
        if (!(v >= 0.0)) r.fail("/fit/frequency_weights", "expected weights >= 0");
    }
    try {
      s.fit = fit_rational(s.gaf, fo);
    } catch (const InputError& e) {  // lag roots <= 0, a singular fit (too few k), ...
      r.fail("/fit", e.what());
    }
    read_channels(r, s);
  };

  if (r.has("/structure/modal") || r.has("/aero/dlm")) {
    // Data-driven model (e.g. Nastran QHH with its modes): modal masses and frequencies, the
    // GAF table from a GAF source file, or by the doublet lattice, at one Mach number.
    const bool modal = r.has("/structure/modal");
    if (modal) read_modal_structure(r, path.parent_path(), s);
    GafSet set;
    if (r.has("/aero/dlm")) {
      set = read_dlm_source(r, path.parent_path(), !modal, s);
    } else {
      if (!r.has("/aero/gaf"))
        r.fail("/aero/gaf", "a modal-data structure needs a GAF source file");
      set = read_gaf_source(path.parent_path() / r.text("/aero/gaf"));
    }
    read_damping();
    try {
      s.gaf = set.at_mach(r.number_or("/aero/mach", set.min_mach()));
    } catch (const InputError& e) {
      r.fail("/aero/mach", e.what());
    }
    if (s.gaf.num_modes() != s.structure.num_modes())
      r.fail("/aero/gaf", "the GAF table has " + std::to_string(s.gaf.num_modes()) +
                              " modes, the structure " + std::to_string(s.structure.num_modes()));
    s.structure.names = s.gaf.mode_names;
    read_fit();
    read_row_outputs(r, s.structure.num_modes(), s.outputs);
    s.structure.units = units;
    s.outputs.units = units;
    return s;
  }

  // Strip-theory settings (beam wing and typical section).
  WingStripOptions w;
  const std::string st = "/aero/strip_theory";
  w.semichord = r.number(st + "/semichord");
  w.axis = r.number(st + "/axis");
  w.hinge = r.number_or(st + "/hinge", 1.0);
  w.gust = r.has(st + "/gust") && r.flag(st + "/gust");
  const std::vector<double> k = r.k_list("/aero/k");

  if (r.has("/structure/typical_section")) {
    // One Theodorsen section (weight 1 m: per unit span), as a one-station `strip_theory:` GAF
    // file (models/typical_section/typical_section_gaf.yaml) would give it.
    read_typical_section(r, w.semichord, s.density, s);
    read_damping();
    StripModel sm;
    sm.reference_semichord = w.semichord;
    sm.stations.push_back({0.0, {w.semichord, w.axis, w.hinge}, 0.0, 1.0});
    sm.modes = {{"plunge", {1.0}, {0.0}, {}}, {"pitch", {0.0}, {1.0}, {}}};
    if (w.hinge < 1.0) sm.controls.push_back({"flap", {0.0}, {0.0}, {1.0}});
    if (w.gust) sm.gusts.push_back("gust");
    try {
      s.gaf = strip_theory_gaf(sm, k);
    } catch (const InputError& e) {
      r.fail(st, e.what());
    }
    s.gaf.source = path.string() + " (Theodorsen typical section)";
    read_fit();
    read_row_outputs(r, 2, s.outputs);
    s.structure.units = units;
    s.outputs.units = units;
    return s;
  }

  // Structure: a beam model file and the modes kept.
  const std::filesystem::path beam_path = path.parent_path() / r.text("/structure/file");
  BeamFile bf = read_beam_file(beam_path);
  if (r.has("/structure/modes")) bf.selection.count = r.at("/structure/modes").integer(1, 10000);
  const BeamMatrices bm = assemble(bf.beam);
  const ModalModel mm = make_modal_model(bm, 0.0, bf.selection);
  s.structure = ModalStructure::from_second_order(mm.model);
  read_damping();

  // Strip theory over the beam modes.
  w.strips = r.integer_or(st + "/strips", 40, 1, 100000);
  if (r.has(st + "/flap")) {
    const std::vector<double> f = r.numbers(st + "/flap");
    if (f.size() != 2 || !(f[1] > f[0])) r.fail(st + "/flap", "expected [start, end] in m");
    w.flap_start = f[0];
    w.flap_end = f[1];
  }
  s.gaf = strip_theory_gaf(wing_strip_model(mm, bf.beam.length, w), k);
  s.gaf.source = path.string() + " (Theodorsen strip theory)";

  read_fit();
  if (r.has("/outputs")) {
    std::vector<SensorPoint> sensors;
    std::vector<LoadStation> loads;
    if (r.has("/outputs/sensors"))
      for (std::size_t i = 0; i < r.at("/outputs/sensors").size(); ++i) {
        const std::string p = "/outputs/sensors/" + std::to_string(i);
        r.keys(p, {"name", "y", "x", "row"});  // row: the message below
        if (r.has(p + "/row"))
          r.fail(p + "/row",
                 "a beam model's sensors are given by `y` and `x` (rows are for "
                 "modal-data and typical-section structures)");
        sensors.push_back(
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
        loads.push_back(l);
      }
    try {
      s.outputs = wing_structural_outputs(mm, bf.beam, w, k, sensors, loads);
      s.outputs.frequency_weights = s.fit_options.frequency_weights;
    } catch (const InputError& e) {
      r.fail("/outputs", e.what());
    }
  }
  s.structure.units = units;
  s.outputs.units = units;
  return s;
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
