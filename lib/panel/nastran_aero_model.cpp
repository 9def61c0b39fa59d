#include "asekit/panel/nastran_aero_model.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/panel/detail/nastran_geometry.hpp"
#include "asekit/panel/detail/nastran_splines.hpp"

namespace ase {

namespace {

using detail::Frame;

const std::set<std::string>& known_cards() {
  static const std::set<std::string> k{
      "GRID",    "CORD2R",  "CORD2C",  "CORD2S", "CAERO1", "PAERO1", "AEFACT", "AERO",    "MKAERO1",
      "MKAERO2", "SPLINE1", "SPLINE2", "SET1",   "AELIST", "AESURF", "FLFACT", "FLUTTER", "GUST"};
  return k;
}

std::string where(const NastranCard& c) {
  return c.label() + " (" + c.file + ":" + std::to_string(c.line) + ")";
}

std::map<int, const NastranCard*> by_id(const NastranDeck& deck, const std::string& name) {
  std::map<int, const NastranCard*> m;
  for (const NastranCard* c : deck.find(name)) {
    const int id = c->integer(1, "ID");
    if (m.count(id)) c->fail(name + " " + std::to_string(id) + " is defined twice");
    m[id] = c;
  }
  return m;
}

const NastranCard& lookup(const std::map<int, const NastranCard*>& m, int id, const char* name,
                          const NastranCard& referrer, int field, const std::string& what) {
  const auto it = m.find(id);
  if (it == m.end())
    referrer.fail(
        field, what,
        std::string("the id of a ") + name + " card (none has " + std::to_string(id) + ")");
  return *it->second;
}

std::vector<double> divisions(const NastranCard& c, int n_field, int list_field, const char* what,
                              const std::map<int, const NastranCard*>& aefact) {
  const int n = c.integer_or(n_field, 0, what);
  if (n > 0) return uniform_divisions(n);
  if (n < 0) c.fail(n_field, what, "a box count >= 1, or 0 with an AEFACT list");
  const std::string list = list_field == 6 ? "LSPAN" : "LCHORD";
  if (c.blank(list_field))
    c.fail(n_field, what, "a box count >= 1 (or 0 with " + list + ", an AEFACT id)");
  const NastranCard& f = lookup(aefact, c.integer(list_field, list), "AEFACT", c, list_field, list);
  std::vector<double> d;
  for (int k = 2; k <= f.size(); ++k)
    if (!f.blank(k)) d.push_back(f.real(k, "D" + std::to_string(k - 1)));
  return d;
}

// FLFACT values: a list, or F1 THRU FNF NF FMID (MSC QRG FLFACT, remark 3).
std::vector<double> flfact_values(const NastranCard& c) {
  std::vector<double> v;
  if (c.text(3) == "THRU") {
    const double f1 = c.real(2, "F1"), fn = c.real(4, "FNF");
    const int nf = c.integer(5, "NF");
    if (nf < 2) c.fail(5, "NF", "an integer >= 2");
    const double fm = c.real_or(6, 0.5 * (f1 + fn), "FMID");
    for (int i = 1; i <= nf; ++i) {
      const double a = (fn - fm) * (nf - i), b = (fm - f1) * (i - 1);
      v.push_back((f1 * a + fn * b) / (a + b));
    }
    return v;
  }
  for (int k = 2; k <= c.size(); ++k)
    if (!c.blank(k)) v.push_back(c.real(k, "F" + std::to_string(k - 1)));
  if (v.empty()) c.fail(2, "F1", "at least one value");
  return v;
}

}  // namespace

NastranAeroModel nastran_aero_model(const NastranDeck& deck) {
  NastranAeroModel m;
  m.source = deck.path.string();
  const detail::Frames frames(deck);
  const auto grids = detail::read_grids(deck, frames);

  // The aerodynamic frame and reference values.
  Frame aero;
  const auto aero_cards = deck.find("AERO");
  if (aero_cards.size() > 1) aero_cards[1]->fail("a second AERO card (one is expected)");
  if (!aero_cards.empty()) {
    const NastranCard& a = *aero_cards[0];
    aero = frames.at(a.integer_or(1, 0, "ACSID"), a, 1, "ACSID");
    if (aero.kind != Frame::Kind::rectangular)
      a.fail(1, "ACSID", "a rectangular system (CORD2R or 0)");
    m.reference_chord = a.real_or(3, 0.0, "REFC");
    m.reference_density = a.real_or(4, 0.0, "RHOREF");
    const int symxz = a.integer_or(5, 0, "SYMXZ"), symxy = a.integer_or(6, 0, "SYMXY");
    if (symxz < -1 || symxz > 1) a.fail(5, "SYMXZ", "-1, 0 or 1");
    if (symxy != 0)
      a.fail(6, "SYMXY", "0 (symmetry about the x-y plane, ground effect, is not supported)");
    m.symmetry = symxz == 1    ? Symmetry::symmetric
                 : symxz == -1 ? Symmetry::antisymmetric
                               : Symmetry::none;
  }
  const Eigen::Matrix3d to_aero = aero.axes.transpose();
  auto point = [&](const Vector3& basic) { return Vector3(to_aero * (basic - aero.origin)); };
  for (const auto& [id, g] : grids) m.grid_frames[id] = to_aero * g.cd_basis;

  // Panels.
  const auto aefact = by_id(deck, "AEFACT");
  const auto paero = by_id(deck, "PAERO1");
  std::vector<LiftingPanel> panels;
  std::map<int, int> panel_of_eid;  // CAERO1 EID -> index
  std::vector<const NastranCard*> panel_cards;
  for (const NastranCard* cp : deck.find("CAERO1")) {
    const NastranCard& c = *cp;
    LiftingPanel p;
    p.name = where(c);
    const int eid = c.integer(1, "EID");
    if (eid <= 0) c.fail(1, "EID", "an integer > 0");
    p.first_box_id = eid;
    if (!c.blank(2)) {
      const auto it = paero.find(c.integer(2, "PID"));
      if (it == paero.end()) {
        m.warnings.push_back(p.name + ": PAERO1 " + c.text(2) +
                             " not found (it only lists bodies, which are not modelled)");
      } else {
        for (int k = 2; k <= it->second->size(); ++k)
          if (!it->second->blank(k))
            it->second->fail(k, "B" + std::to_string(k - 1),
                             "a blank field (slender bodies are not supported)");
      }
    }
    const Frame& f = frames.at(c.integer_or(3, 0, "CP"), c, 3, "CP");
    p.root_leading_edge = point(
        f.to_basic({c.real_or(9, 0.0, "X1"), c.real_or(10, 0.0, "Y1"), c.real_or(11, 0.0, "Z1")}));
    p.tip_leading_edge = point(
        f.to_basic({c.real_or(13, 0.0, "X4"), c.real_or(14, 0.0, "Y4"), c.real_or(15, 0.0, "Z4")}));
    p.root_chord = c.real_or(12, 0.0, "X12");
    p.tip_chord = c.real_or(16, 0.0, "X43");
    p.span_divisions = divisions(c, 4, 6, "NSPAN", aefact);
    p.chord_divisions = divisions(c, 5, 7, "NCHORD", aefact);
    p.group = c.integer_or(8, 1, "IGID");
    if (panel_of_eid.count(eid)) c.fail("CAERO1 " + std::to_string(eid) + " is defined twice");
    panel_of_eid[eid] = static_cast<int>(panels.size());
    panels.push_back(p);
    panel_cards.push_back(cp);
  }
  m.layout = build_box_layout(std::move(panels));

  if (!deck.find("MKAERO1").empty() || !deck.find("MKAERO2").empty())
    m.mach_k = nastran_aero_cards(deck).pairs;

  // Splines.
  const auto sets = by_id(deck, "SET1");
  detail::SplineContext ctx{m.layout, panel_of_eid, grids, sets, frames, to_aero, aero.origin};
  for (const NastranCard& c : deck.cards)
    if (c.name == "SPLINE1" || c.name == "SPLINE2")
      m.splines.push_back(detail::make_spline(c, ctx));
  std::vector<std::string> splined(m.layout.boxes.size());
  for (const auto& s : m.splines)
    for (int b : s.boxes) {
      auto& owner = splined[static_cast<std::size_t>(b)];
      if (!owner.empty())
        throw InputError(s.name + ": box " +
                         std::to_string(m.layout.boxes[static_cast<std::size_t>(b)].id) +
                         " is already interpolated by " + owner);
      owner = s.name;
    }
  const auto loose = std::count(splined.begin(), splined.end(), std::string());
  if (loose > 0)
    m.warnings.push_back(m.source + ": " + std::to_string(loose) + " of " +
                         std::to_string(m.layout.num_boxes()) +
                         " boxes are not interpolated by any spline: they do not move with the "
                         "modes");

  // Control surfaces: rotation about the y axis of CID1 (right-hand rule: trailing edge down
  // for a hinge axis pointing outboard of a right wing, x aft).
  const auto aelist = by_id(deck, "AELIST");
  const auto surfaces = deck.find("AESURF");
  const int nb = m.layout.num_boxes();
  m.control_displacement = Eigen::MatrixXd::Zero(nb, static_cast<Eigen::Index>(surfaces.size()));
  m.control_slope = m.control_displacement;
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    const NastranCard& c = *surfaces[s];
    m.control_names.push_back(c.fields.size() >= 2 ? c.fields[1].text : "control");
    if (c.blank(2)) c.fail(2, "LABEL", "a name");
    const double eff = c.real_or(7, 1.0, "EFF");
    if (!c.blank(8) && c.text(8) != "LDW")
      c.fail(8, "LDW",
             "LDW or blank (NOLDW, no aerodynamic effect of the surface, is not supported)");
    for (int part = 0; part < 2; ++part) {
      const int fc = 3 + 2 * part, fl = 4 + 2 * part;
      if (part == 1 && c.blank(fc) && c.blank(fl)) continue;
      const Frame& h =
          frames.at(c.integer(fc, part ? "CID2" : "CID1"), c, fc, part ? "CID2" : "CID1");
      if (h.kind != Frame::Kind::rectangular)
        c.fail(fc, part ? "CID2" : "CID1", "a rectangular system (the hinge line is its y axis)");
      const Vector3 axis = to_aero * h.axes.col(1), origin = point(h.origin);
      const NastranCard& list = lookup(aelist, c.integer(fl, part ? "ALID2" : "ALID1"), "AELIST", c,
                                       fl, part ? "ALID2" : "ALID1");
      for (int id : detail::id_list(list, 2, "E")) {
        const int b = m.layout.box_index(id);
        if (b < 0) list.fail("box " + std::to_string(id) + " is not a box of any CAERO1 panel");
        const BoxMotion h =
            hinge_rotation(m.layout.boxes[static_cast<std::size_t>(b)], origin, axis);
        m.control_displacement(b, static_cast<Eigen::Index>(s)) = eff * h.displacement;
        m.control_slope(b, static_cast<Eigen::Index>(s)) = eff * h.slope;
      }
    }
  }

  const auto gusts = deck.find("GUST");
  if (!gusts.empty()) {
    m.gust_reference_x = gusts[0]->real_or(4, 0.0, "X0");
    for (const NastranCard* g : gusts)
      if (g->real_or(4, 0.0, "X0") != m.gust_reference_x)
        m.warnings.push_back(where(*g) +
                             ": X0 differs from the first GUST card's; the gust "
                             "columns use " +
                             format_double(m.gust_reference_x));
  }

  // Flutter cases (PK): every density ratio with every Mach number of the FLFACT lists.
  const auto flfact = by_id(deck, "FLFACT");
  for (const NastranCard* cp : deck.find("FLUTTER")) {
    const NastranCard& c = *cp;
    const std::string method = c.text(2);
    if (method != "PK")
      c.fail(2, "METHOD", "PK (the p-k method; K, KE, PKNL and PKS are not supported)");
    const std::string imeth = c.text(6);
    if (!imeth.empty() && imeth != "L" && imeth != "S") c.fail(6, "IMETH", "L, S or blank");
    if (!(m.reference_density > 0.0))
      c.fail(3, "DENS", "an AERO card with RHOREF > 0 (DENS lists density ratios)");
    const auto dens = flfact_values(lookup(flfact, c.integer(3, "DENS"), "FLFACT", c, 3, "DENS"));
    const auto mach = flfact_values(lookup(flfact, c.integer(4, "MACH"), "FLFACT", c, 4, "MACH"));
    auto v = flfact_values(lookup(flfact, c.integer(5, "RFREQ"), "FLFACT", c, 5, "RFREQ"));
    for (double& x : v) x = std::abs(x);  // negative velocities only ask for printed vectors
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    for (double r : dens)
      for (double mm : mach) {
        if (!(r > 0.0)) c.fail(3, "DENS", "density ratios > 0");
        NastranFlutterCase fc;
        fc.id = c.integer(1, "SID");
        fc.density_ratio = r;
        fc.density = r * m.reference_density;
        fc.mach = mm;
        fc.velocities = v;
        fc.interpolation = imeth == "S" ? GafInterpolation::spline : GafInterpolation::linear;
        m.flutter.push_back(fc);
      }
  }

  // Everything else, once per name.
  std::map<std::string, int> unknown;
  for (const NastranCard& c : deck.cards)
    if (!known_cards().count(c.name)) ++unknown[c.name];
  if (!unknown.empty()) {
    std::string list;
    for (const auto& [name, n] : unknown)
      list += (list.empty() ? "" : ", ") + name + (n > 1 ? " (" + std::to_string(n) + ")" : "");
    m.warnings.push_back(m.source + ": cards not used by the doublet-lattice model: " + list);
  }
  return m;
}

NastranAeroModel read_nastran_aero_model(const std::filesystem::path& deck) {
  return nastran_aero_model(read_nastran_deck(deck));
}

DlmModel nastran_dlm_model(const NastranAeroModel& aero, const ModeShapes& modes, bool gust) {
  DlmModel d;
  d.layout = aero.layout;
  d.symmetry = aero.symmetry;
  d.reference_chord = aero.reference_chord;
  d.gust_reference_x = aero.gust_reference_x;
  d.source = aero.source;
  d.warnings = aero.warnings;
  d.warnings.insert(d.warnings.end(), modes.warnings.begin(), modes.warnings.end());
  for (const auto& mode : modes.modes) d.mode_names.push_back("mode" + std::to_string(mode.id));
  d.control_names = aero.control_names;
  if (gust) d.gust_names = {"gust"};
  const int nb = aero.layout.num_boxes(), nm = modes.num_modes();
  const auto nc = static_cast<int>(aero.control_names.size());
  d.displacement = Eigen::MatrixXd::Zero(nb, nm + nc);
  d.slope = d.displacement;
  for (const auto& s : aero.splines) {
    Eigen::MatrixXd g(6 * static_cast<Eigen::Index>(s.grids.size()), nm);
    for (std::size_t i = 0; i < s.grids.size(); ++i) {
      const int row = modes.point_index(s.grids[i]);
      if (row < 0)
        throw InputError(s.name + ": grid " + std::to_string(s.grids[i]) + " has no values in " +
                         modes.source + " (the modes file must give every spline grid)");
      const auto fit = aero.grid_frames.find(s.grids[i]);
      if (fit == aero.grid_frames.end())
        throw InputError(s.name + ": grid " + std::to_string(s.grids[i]) + " has no GRID card");
      for (int k = 0; k < nm; ++k) {
        const Eigen::Matrix<double, 6, 1> v = modes.values[static_cast<std::size_t>(k)].row(row);
        g.block<3, 1>(6 * static_cast<Eigen::Index>(i), k) = fit->second * v.head<3>();
        g.block<3, 1>(6 * static_cast<Eigen::Index>(i) + 3, k) = fit->second * v.tail<3>();
      }
    }
    const Eigen::MatrixXd h = s.displacement * g, sl = s.slope * g;
    for (std::size_t r = 0; r < s.boxes.size(); ++r) {
      d.displacement.row(s.boxes[r]).head(nm) = h.row(static_cast<Eigen::Index>(r));
      d.slope.row(s.boxes[r]).head(nm) = sl.row(static_cast<Eigen::Index>(r));
    }
  }
  d.displacement.rightCols(nc) = aero.control_displacement;
  d.slope.rightCols(nc) = aero.control_slope;
  return d;
}

}  // namespace ase
