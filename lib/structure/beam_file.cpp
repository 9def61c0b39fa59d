#include "asekit/structure/beam_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "asekit/core/error.hpp"
#include "asekit/io/document.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {
namespace fs = std::filesystem;

namespace {

// A number (uniform) or a list of [x/L, value] pairs.
PropertyTable table(const Node& v, double scale) {
  if (v.is_scalar()) return PropertyTable::uniform(scale * v.number());
  if (!v.is_list()) v.fail_expected("a number or a list of [x/L, value] pairs");
  PropertyTable t;
  for (const Node& e : v.items()) {
    if (!e.is_list() || e.size() != 2) e.fail_expected("a pair [x/L, value]");
    t.x.push_back(e[std::size_t{0}].number());
    t.value.push_back(scale * e[std::size_t{1}].number());
  }
  return t;
}

// A number or a list of numbers.
std::vector<double> numbers(const Node& v) {
  if (v.is_scalar()) return {v.number()};
  return v.numbers();
}

DofKind dof_from(const Node& v) {
  return v.choice<DofKind>({{"axial", DofKind::axial},
                            {"u", DofKind::axial},
                            {"lag", DofKind::lag},
                            {"v", DofKind::lag},
                            {"flap", DofKind::flap},
                            {"w", DofKind::flap},
                            {"torsion", DofKind::torsion},
                            {"phi", DofKind::torsion},
                            {"flap_slope", DofKind::flap_slope},
                            {"lag_slope", DofKind::lag_slope}});
}

// Angle keys come as NAME (rad) or NAME_deg.
std::optional<double> angle(const Node& node, const std::string& key) {
  if (node.has(key)) return node[key].number();
  if (node.has(key + "_deg")) return node[key + "_deg"].number() * std::numbers::pi / 180.0;
  return std::nullopt;
}

}  // namespace

bool is_structure_file(const fs::path& path) {
  // The one kind rule (docs/file-formats.md, "File kinds"): `kind: structure`, or no `kind:`
  // and a top-level `structure:` block. An aeroelastic file has a `structure:` block too.
  try {
    return file_kind(path, "") == "structure";
  } catch (const Error&) {
    return false;  // not readable as YAML or JSON: the caller's reader says why
  }
}

BeamFile read_beam_file(const fs::path& path) {
  const Document doc = Document::load(path);
  const Node top = doc.root();
  if (!top.is_mapping())
    top.fail_expected("a mapping with a 'structure' block (docs/structure.md)");
  top.keys({"kind", "structure"});
  doc.require_kind("structure", "a structure model (docs/structure.md)");
  const Node s = top["structure"];
  if (!s.is_mapping()) s.fail_expected("a 'structure' mapping (docs/structure.md)");
  s.keys({"name",
          "length",
          "reference_length",
          "elements",
          "mesh",
          "nodes",
          "axial_order",
          "torsion_order",
          "gauss_points",
          "active",
          "root",
          "pitch",
          "pitch_deg",
          "rotation",
          "properties",
          "rcas_property_file",
          "point_masses",
          "springs",
          "modal_damping",
          "modes",
          "description"});
  BeamFile f;
  BeamModel& b = f.beam;
  b.source = path.string();
  if (s.has("name")) b.name = s["name"].text();
  if (!s.has("length")) s["length"].fail_expected("the flexible length (m)");
  b.length = s["length"].number();
  b.reference_length = s["reference_length"].number_or(b.reference_length);
  b.elements = s["elements"].count_or(b.elements, SizeLimit::elements, -1000000000);
  if (s.has("mesh"))
    b.mesh = s["mesh"].choice<MeshKind>(
        {{"uniform", MeshKind::uniform}, {"stations", MeshKind::stations}});
  if (s.has("nodes")) b.node_x = numbers(s["nodes"]);
  b.axial_order = s["axial_order"].integer_or(b.axial_order, -1000000000, 1000000000);
  b.torsion_order = s["torsion_order"].integer_or(b.torsion_order, -1000000000, 1000000000);
  b.gauss_points = s["gauss_points"].integer_or(b.gauss_points, -1000000000, 1000000000);
  if (s.has("active")) {
    const Node v = s["active"];
    if (!v.is_list()) v.fail_expected("a list such as [flap, lag, torsion]");
    b.active = {false, false, false, false};
    for (const Node& e : v.items()) {
      *e.choice<bool*>({{"axial", &b.active.axial},
                        {"lag", &b.active.lag},
                        {"flap", &b.active.flap},
                        {"torsion", &b.active.torsion}}) = true;
    }
  }
  if (!s.has("root"))
    s["root"].fail_expected(
        "a 'root' boundary condition: clamped, pinned or free (springs: add a 'springs' list "
        "with root: free)");
  b.root = s["root"].choice<Boundary>(
      {{"clamped", Boundary::clamped}, {"pinned", Boundary::pinned}, {"free", Boundary::free}});
  if (auto a = angle(s, "pitch")) b.pitch = *a;
  if (s.has("rotation")) {
    const Node v = s["rotation"];
    v.keys({"speed", "hub_radius", "precone", "precone_deg"});
    b.rotation.speed = v["speed"].number_or(b.rotation.speed);
    b.rotation.hub_radius = v["hub_radius"].number_or(b.rotation.hub_radius);
    if (auto a = angle(v, "precone")) b.rotation.precone = *a;
  }
  if (s.has("rcas_property_file")) {
    const fs::path pf = s["rcas_property_file"].path();
    double lref = 0;
    read_rcas_properties(pf, b.properties, lref);
    if (lref > 0 && b.reference_length == 0) b.reference_length = lref;
  }
  bool polar_tension_radius = false;
  if (s.has("properties")) {
    const Node v = s["properties"];
    if (!v.is_mapping()) v.fail_expected("a mapping of property tables");
    auto& q = b.properties;
    const std::vector<std::pair<std::string, PropertyTable*>> tables = {
        {"mass", &q.mass},
        {"ei_flap", &q.ei_flap},
        {"ei_lag", &q.ei_lag},
        {"ei_cross", &q.ei_cross},
        {"gj", &q.gj},
        {"ea", &q.ea},
        {"mass_radius_y", &q.mass_radius_y},
        {"mass_radius_z", &q.mass_radius_z},
        {"cg_y", &q.cg_y},
        {"cg_z", &q.cg_z},
        {"tc_y", &q.tc_y},
        {"tc_z", &q.tc_z},
        {"ea_y", &q.ea_y},
        {"ea_z", &q.ea_z},
        {"twist", &q.twist},
        {"twist_deg", &q.twist},
        {"tension_radius", &q.tension_radius}};
    std::vector<std::string> allowed;
    for (const auto& t : tables) allowed.push_back(t.first);
    v.keys(allowed);
    for (const auto& [key, e] : v.entries()) {
      if (key == "tension_radius" && e.is_scalar() && e.text() == "polar_mass_radius") {
        polar_tension_radius = true;  // set below, once the mass radii are known
        continue;
      }
      for (const auto& [name, t] : tables)
        if (name == key) *t = table(e, key == "twist_deg" ? std::numbers::pi / 180.0 : 1.0);
    }
  }
  if (polar_tension_radius) {
    // k_A = sqrt(k_y^2 + k_z^2) at the union of the mass-radius stations (homogeneous section).
    const auto& ky = b.properties.mass_radius_y;
    const auto& kz = b.properties.mass_radius_z;
    std::vector<double> st = ky.x;
    st.insert(st.end(), kz.x.begin(), kz.x.end());
    std::sort(st.begin(), st.end());
    st.erase(std::unique(st.begin(), st.end()), st.end());
    if (st.empty())
      s["properties"]["tension_radius"].fail(
          "polar_mass_radius needs mass_radius_y or mass_radius_z");
    PropertyTable& t = b.properties.tension_radius;
    for (double x : st) {
      const double a = ky.empty() ? 0.0 : ky.at(x), c = kz.empty() ? 0.0 : kz.at(x);
      t.x.push_back(x);
      t.value.push_back(std::sqrt(a * a + c * c));
    }
  }
  if (s.has("point_masses")) {
    const Node v = s["point_masses"];
    if (!v.is_list()) v.fail_expected("a list of point masses");
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Node e = v[i];
      if (!e.is_mapping()) e.fail_expected("a point mass (a mapping with x and mass)");
      e.keys({"name", "x", "mass", "offset", "inertia"});
      PointMass pm;
      pm.name = e["name"].text_or("mass" + std::to_string(i + 1));
      if (!e.has("x") || !e.has("mass")) e.fail("point mass needs 'x' (m) and 'mass' (kg)");
      pm.x = e["x"].number();
      pm.mass = e["mass"].number();
      if (e.has("offset")) {
        const auto o = numbers(e["offset"]);
        if (o.size() != 3) e["offset"].fail_expected("[x, y, z] (m)");
        pm.offset = {o[0], o[1], o[2]};
      }
      if (e.has("inertia")) {
        const auto o = numbers(e["inertia"]);
        if (o.size() != 3 && o.size() != 6)
          e["inertia"].fail_expected("[Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)");
        for (std::size_t k = 0; k < o.size(); ++k) pm.inertia[k] = o[k];
      }
      b.masses.push_back(pm);
    }
  }
  if (s.has("springs")) {
    const Node v = s["springs"];
    if (!v.is_list()) v.fail_expected("a list of springs");
    for (const Node& e : v.items()) {
      if (!e.is_mapping()) e.fail_expected("a spring (a mapping with x, dof and stiffness)");
      e.keys({"x", "dof", "stiffness"});
      if (!e.has("x") || !e.has("dof") || !e.has("stiffness"))
        e.fail("spring needs 'x' (m), 'dof' and 'stiffness'");
      b.springs.push_back({e["x"].number(), dof_from(e["dof"]), e["stiffness"].number()});
    }
  }
  if (s.has("modal_damping")) b.modal_damping = numbers(s["modal_damping"]);
  if (s.has("modes")) {
    const Node v = s["modes"];
    v.keys({"count", "min_frequency", "max_frequency", "types"});
    f.selection.count = v["count"].count_or(f.selection.count, SizeLimit::signals);
    f.selection.min_frequency = v["min_frequency"].number_or(f.selection.min_frequency);
    f.selection.max_frequency = v["max_frequency"].number_or(f.selection.max_frequency);
    if (v.has("types")) f.selection.types = v["types"].texts();
  }
  f.selection.damping = b.modal_damping;
  b.validate();
  return f;
}

void read_rcas_properties(const fs::path& path, SectionTables& q, double& lref) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open the RCAS property file");
  const std::map<std::string, PropertyTable*> keys = {
      {"BSTRUCTW", &q.twist}, {"BMPL", &q.mass},           {"BEIYY", &q.ei_flap},
      {"BEIZZ", &q.ei_lag},   {"BEIYZ", &q.ei_cross},      {"BGJ", &q.gj},
      {"BEA", &q.ea},         {"BKMYY", &q.mass_radius_y}, {"BKMZZ", &q.mass_radius_z},
      {"BCGOFF", &q.cg_y},    {"BCGOFFZ", &q.cg_z},        {"BTOFFY", &q.tc_y},
      {"BTOFFZ", &q.tc_z}};
  std::map<std::string, std::vector<double>> data;
  std::map<std::string, int> key_line;
  std::string line, current;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    std::istringstream ls(line);
    std::string tok;
    if (!(ls >> tok)) continue;
    if (tok == "!M") {
      if (!(ls >> current))
        throw InputError(path.string() + ", line " + std::to_string(ln) +
                         ": '!M' without a property name");
      for (auto& c : current) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      data[current];
      key_line[current] = ln;
      continue;
    }
    if (tok[0] == '!') continue;
    if (current.empty())
      throw InputError(path.string() + ", line " + std::to_string(ln) + ": data '" + tok +
                       "' before the first '!M NAME' line");
    do {
      double d = 0;
      if (!parse_double(tok, d))
        throw InputError(path.string() + ", line " + std::to_string(ln) + ", key " + current +
                         ": found '" + tok + "'; expected a number");
      data[current].push_back(d);
    } while (ls >> tok && tok[0] != '!');
  }
  auto where = [&](const std::string& k) {
    return path.string() + ", line " + std::to_string(key_line[k]) + ", key " + k;
  };
  double ymod = 1, smod = 1;
  for (const auto& [k, v] : data) {
    if (k == "REFLENGTH" || k == "BYMODUL" || k == "BSMODUL") {
      if (v.size() != 1)
        throw InputError(where(k) + ": expected one value, found " + std::to_string(v.size()));
      (k == "REFLENGTH" ? lref : k == "BYMODUL" ? ymod : smod) = v[0];
      continue;
    }
    if (k == "BMISC") continue;  // undocumented flags (NREL/TP-500-35328 App. A)
    if (v.size() % 2 != 0)
      throw InputError(where(k) + ": " + std::to_string(v.size()) +
                       " numbers; expected (x/L, value) pairs");
    if (k == "BKMYZ") {
      for (std::size_t i = 1; i < v.size(); i += 2)
        if (v[i] != 0)
          throw InputError(where(k) + ": non-zero cross radius of gyration is not supported");
      continue;
    }
    auto it = keys.find(k);
    if (it == keys.end())
      throw InputError(where(k) +
                       ": unknown RCAS property; expected one of REFLENGTH BSTRUCTW "
                       "BMPL BEIYY BEIZZ BEIYZ BGJ BEA BKMYY BKMZZ BKMYZ BCGOFF BCGOFFZ BTOFFY "
                       "BTOFFZ BYMODUL BSMODUL BMISC");
    PropertyTable t;
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) {
      t.x.push_back(v[i]);
      t.value.push_back(v[i + 1]);
    }
    *it->second = t;
    if (k == "BTOFFY") q.ea_y = t;
    if (k == "BTOFFZ") q.ea_z = t;
  }
  for (auto* t : {&q.ei_flap, &q.ei_lag, &q.ei_cross, &q.ea})
    for (double& v : t->value) v *= ymod;
  for (double& v : q.gj.value) v *= smod;
}

}  // namespace ase
