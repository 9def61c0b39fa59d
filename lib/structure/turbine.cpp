// The parked elastic wind turbine from an ElastoDyn deck (structure/turbine.hpp).
#include "asekit/structure/turbine.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "asekit/core/error.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;
using Vec3 = Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;

// An ElastoDyn-style file: "value key - comment" lines and the tables after a section title.
struct FastFile {
  fs::path path;
  std::vector<std::string> lines;
  std::map<std::string, std::pair<std::string, int>> values;  // key -> (value, line)

  explicit FastFile(const fs::path& p) : path(p) {
    std::ifstream in(p);
    if (!in) throw InputError(p.string() + ": cannot open the file");
    std::string line;
    int no = 0;
    while (std::getline(in, line)) {
      ++no;
      lines.push_back(line);
      std::istringstream ss(line);
      std::string v, k;
      if (ss >> v >> k && !k.empty() && k != "-" && !values.count(k)) values[k] = {v, no};
    }
  }
  std::string where(const std::string& key) const {
    const auto it = values.find(key);
    return path.string() + (it == values.end() ? "" : ":" + std::to_string(it->second.second)) +
           ": " + key;
  }
  const std::string& raw(const std::string& key) const {
    const auto it = values.find(key);
    if (it == values.end())
      throw InputError(path.string() + ": key '" + key +
                       "' not found; expected an ElastoDyn/"
                       "ServoDyn input line '<value> " +
                       key + "'");
    return it->second.first;
  }
  bool has(const std::string& key) const { return values.count(key) > 0; }
  double number(const std::string& key) const {
    const std::string& v = raw(key);
    try {
      std::size_t used = 0;
      const double d = std::stod(v, &used);
      if (used == v.size() && std::isfinite(d)) return d;
    } catch (const std::exception&) {
    }
    throw InputError(where(key) + ": found '" + v + "'; expected a number");
  }
  bool flag(const std::string& key) const {
    std::string v = raw(key);
    std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::tolower(c); });
    if (v == "true" || v == "t") return true;
    if (v == "false" || v == "f") return false;
    throw InputError(where(key) + ": found '" + raw(key) + "'; expected True or False");
  }
  std::string text(const std::string& key) const {
    std::string v = raw(key);
    if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
    return v;
  }
  // `rows` rows of `cols` numbers after the line containing `title` and two header lines.
  std::vector<std::vector<double>> table(const std::string& title, int rows, int cols) const {
    std::size_t at = lines.size();
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (lines[i].find(title) != std::string::npos) at = i;
    if (at == lines.size())
      throw InputError(path.string() + ": no '" + title + "' section; expected an ElastoDyn file");
    std::vector<std::vector<double>> t;
    for (int r = 0; r < rows; ++r) {
      const std::size_t li = at + 3 + static_cast<std::size_t>(r);
      if (li >= lines.size())
        throw InputError(path.string() + ": '" + title + "' ends after " + std::to_string(r) +
                         " rows; expected " + std::to_string(rows));
      std::istringstream ss(lines[li]);
      std::vector<double> row;
      std::string tok;
      while (static_cast<int>(row.size()) < cols && ss >> tok) {
        try {
          row.push_back(std::stod(tok));
        } catch (const std::exception&) {
          break;
        }
      }
      if (static_cast<int>(row.size()) < cols)
        throw InputError(path.string() + ":" + std::to_string(li + 1) + ": found '" + lines[li] +
                         "'; expected " + std::to_string(cols) + " numbers of '" + title + "'");
      if (!t.empty() && !(row[0] > t.back()[0]))
        throw InputError(path.string() + ":" + std::to_string(li + 1) + ": station " +
                         std::to_string(row[0]) + " does not increase (previous " +
                         std::to_string(t.back()[0]) + ")");
      t.push_back(row);
    }
    if (std::abs(t.front()[0]) > 1e-9 || std::abs(t.back()[0] - 1.0) > 1e-9)
      throw InputError(path.string() + ": '" + title + "' stations run from " +
                       std::to_string(t.front()[0]) + " to " + std::to_string(t.back()[0]) +
                       "; expected 0 to 1");
    return t;
  }
};

PropertyTable column(const std::vector<std::vector<double>>& t, int c, double scale) {
  PropertyTable p;
  for (const auto& r : t) {
    p.x.push_back(r[0]);
    p.value.push_back(scale * r[static_cast<std::size_t>(c)]);
  }
  return p;
}

PropertyTable scaled_max(const PropertyTable& a, const PropertyTable& b, double factor) {
  PropertyTable p = a;
  for (std::size_t i = 0; i < p.value.size(); ++i)
    p.value[i] = factor * std::max(a.value[i], b.value[i]);
  return p;
}

// Makes the stiff axial and torsion properties of an ElastoDyn beam (bending only).
void stiffen(BeamModel& b) {
  b.properties.gj = scaled_max(b.properties.ei_flap, b.properties.ei_lag, 1e3);
  b.properties.ea = scaled_max(b.properties.ei_flap, b.properties.ei_lag, 1e3);
  // A small polar inertia (1 cm radii of gyration) so that the stiff torsion has a mass; its
  // rotary inertia in bending is negligible (ElastoDyn has none).
  b.properties.mass_radius_y = PropertyTable::uniform(0.01);
  b.properties.mass_radius_z = PropertyTable::uniform(0.01);
  b.axial_order = 1;
  b.torsion_order = 1;
}

// int_0^1 of a piecewise-linear table times the length.
double table_integral(const PropertyTable& t, double length) {
  double s = 0;
  for (std::size_t i = 1; i < t.x.size(); ++i)
    s += 0.5 * (t.value[i] + t.value[i - 1]) * (t.x[i] - t.x[i - 1]);
  return s * length;
}

}  // namespace

TurbineSpec read_elastodyn(const fs::path& main, const fs::path& servodyn) {
  const FastFile f(main);
  TurbineSpec s;
  s.source = main.string();
  for (const char* k : {"PtfmSgDOF", "PtfmSwDOF", "PtfmHvDOF", "PtfmRDOF", "PtfmPDOF", "PtfmYDOF",
                        "TeetDOF", "RFrlDOF", "TFrlDOF"})
    if (f.has(k) && f.flag(k))
      throw InputError(f.where(k) +
                       ": True is not supported (platform, teeter and furl DOFs "
                       "are not modelled); expected False");
  if (f.has("Furling") && f.flag("Furling"))
    throw InputError(f.where("Furling") + ": True is not supported; expected False");
  s.blades = static_cast<int>(f.number("NumBl"));
  if (s.blades < 1 || s.blades != f.number("NumBl"))
    throw InputError(f.where("NumBl") + ": found " + f.raw("NumBl") +
                     "; expected a positive integer");
  s.tip_radius = f.number("TipRad");
  s.hub_radius = f.number("HubRad");
  s.precone = f.number("PreCone(1)") * kDeg;
  for (int b = 2; b <= s.blades; ++b)
    if (f.has("PreCone(" + std::to_string(b) + ")") &&
        f.number("PreCone(" + std::to_string(b) + ")") * kDeg != s.precone)
      throw InputError(f.where("PreCone(" + std::to_string(b) + ")") +
                       ": differs from PreCone(1); expected equal cone angles");
  s.overhang = f.number("OverHang");
  s.shaft_tilt = f.number("ShftTilt") * kDeg;
  s.tower_to_shaft = f.number("Twr2Shft");
  s.tower_height = f.number("TowerHt") - f.number("TowerBsHt");
  s.hub_cm = f.number("HubCM");
  s.nacelle_cm = Vec3(f.number("NacCMxn"), f.number("NacCMyn"), f.number("NacCMzn"));
  s.hub_mass = f.number("HubMass");
  s.hub_inertia = f.number("HubIner");
  s.generator_inertia = f.number("GenIner");
  s.nacelle_mass = f.number("NacMass");
  s.nacelle_yaw_inertia = f.number("NacYIner");
  s.gear_ratio = f.number("GBRatio");
  if (!(s.gear_ratio != 0))
    throw InputError(f.where("GBRatio") + ": found " + f.raw("GBRatio") +
                     "; expected a ratio other than 0");
  s.drivetrain_stiffness = f.number("DTTorSpr");
  s.drivetrain_damping = f.number("DTTorDmp");
  if (f.has("Gravity")) s.gravity = f.number("Gravity");
  // Blade files: one blade model; every blade must name the same file.
  const std::string bf = f.text("BldFile(1)");
  for (int b = 2; b <= s.blades; ++b) {
    const std::string key = "BldFile(" + std::to_string(b) + ")";
    if (!f.has(key))
      throw InputError(main.string() + ": NumBl is " + std::to_string(s.blades) + " but '" + key +
                       "' is missing; expected one blade file per blade");
    if (f.text(key) != bf)
      throw InputError(f.where(key) + ": '" + f.text(key) +
                       "' differs from BldFile(1); expected "
                       "identical blades");
  }
  for (int b = 1; b <= s.blades; ++b)
    s.pitch.push_back(f.number("BlPitch(" + std::to_string(b) + ")") * kDeg);
  {
    const FastFile b(main.parent_path() / bf);
    const int n = static_cast<int>(b.number("NBlInpSt"));
    const auto t = b.table("DISTRIBUTED BLADE PROPERTIES", n, 6);
    BeamModel& m = s.blade;
    m.name = "blade";
    m.source = b.path.string();
    m.length = s.tip_radius - s.hub_radius;
    m.properties.twist = column(t, 2, -kDeg);
    m.properties.mass = column(t, 3, b.number("AdjBlMs"));
    m.properties.ei_flap = column(t, 4, b.number("AdjFlSt"));
    m.properties.ei_lag = column(t, 5, b.number("AdjEdSt"));
    stiffen(m);
    m.modal_damping = {0.01 * b.number("BldFlDmp(1)")};
  }
  {
    const FastFile tw(main.parent_path() / f.text("TwrFile"));
    const int n = static_cast<int>(tw.number("NTwInpSt"));
    const auto t = tw.table("DISTRIBUTED TOWER PROPERTIES", n, 4);
    BeamModel& m = s.tower;
    m.name = "tower";
    m.source = tw.path.string();
    m.length = s.tower_height;
    m.properties.mass = column(t, 1, tw.number("AdjTwMa"));
    m.properties.ei_lag = column(t, 2, tw.number("AdjFASt"));   // bending along global x
    m.properties.ei_flap = column(t, 3, tw.number("AdjSSSt"));  // bending along global y
    stiffen(m);
    m.modal_damping = {0.01 * tw.number("TwrFADmp(1)")};
  }
  if (!servodyn.empty()) {
    const FastFile sd(servodyn);
    s.yaw_stiffness = sd.number("YawSpr");
    s.yaw_damping = sd.number("YawDamp");
  }
  return s;
}

namespace {

struct Geometry {
  Vec3 d, top, apex, up;
  std::vector<Vec3> x, y, z, root;  // per blade axes and root position
};

Geometry geometry(const TurbineSpec& s, double azimuth) {
  Geometry g;
  g.d = Vec3(std::cos(s.shaft_tilt), 0.0, std::sin(s.shaft_tilt));
  g.top = Vec3(0, 0, s.tower_height);
  g.apex = g.top + Vec3(0, 0, s.tower_to_shaft) + s.overhang * g.d;
  g.up = (Vec3::UnitZ() - Vec3::UnitZ().dot(g.d) * g.d).normalized();
  for (int b = 0; b < s.blades; ++b) {
    const double psi = azimuth + 2.0 * std::numbers::pi * b / s.blades;
    const Vec3 er = std::cos(psi) * g.up + std::sin(psi) * g.d.cross(g.up);
    const Vec3 x = std::cos(s.precone) * er + std::sin(s.precone) * g.d;
    const Vec3 z = -std::sin(s.precone) * er + std::cos(s.precone) * g.d;
    g.x.push_back(x);
    g.z.push_back(z);
    g.y.push_back(z.cross(x));
    g.root.push_back(g.apex + s.hub_radius * x);
  }
  return g;
}

}  // namespace

Assembly turbine_assembly(const TurbineSpec& s, const TurbineOptions& o) {
  if (s.blades < 1)
    throw InputError(s.source + ": blade count " + std::to_string(s.blades) + "; expected >= 1");
  if (!(s.gear_ratio != 0))
    throw InputError(s.source + ": gear ratio 0; expected a ratio other than 0");
  if (!(s.tip_radius > s.hub_radius))
    throw InputError(s.source + ": TipRad " + std::to_string(s.tip_radius) +
                     " is not above HubRad " + std::to_string(s.hub_radius));
  const Geometry g = geometry(s, o.azimuth);
  Assembly a;
  // Rigid bodies.
  const Vec3 ncg = g.top + s.nacelle_cm;
  const double iz = s.nacelle_yaw_inertia - s.nacelle_mass * (s.nacelle_cm.head<2>().squaredNorm());
  a.bodies.push_back({"nacelle", s.nacelle_mass, ncg, Vec3(0, 0, std::max(0.0, iz)).asDiagonal()});
  a.bodies.push_back(
      {"hub", s.hub_mass, g.apex + s.hub_cm * g.d, s.hub_inertia * g.d * g.d.transpose()});
  a.bodies.push_back({"gear_in", 0.0, g.apex, Eigen::Matrix3d::Zero()});
  a.bodies.push_back({"generator", 0.0, g.apex, s.generator_inertia * g.d * g.d.transpose()});
  // Tower: beam x up, y downwind (fore-aft), z = x cross y (side-side).
  Eigen::Matrix3d ta;
  ta << Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY();
  PlacedBeam tower{"tower", s.tower, Vec3::Zero(), ta, {}, {}};
  tower.model.elements = o.tower_elements;
  const double blade_mass = table_integral(s.blade.properties.mass, s.blade.length);
  if (o.gravity) {
    const double top = s.nacelle_mass + s.hub_mass + s.blades * blade_mass;
    const PropertyTable& m = s.tower.properties.mass;
    const int k = 64;
    for (int i = 0; i <= k; ++i) {
      const double x = s.tower_height * i / k;
      // Weight above x: the tower-top mass and the tower from x up (exact for the linear table).
      double above = 0;
      const int sub = 64;
      for (int j = 0; j < sub; ++j) {
        const double a0 = x + (s.tower_height - x) * j / sub,
                     a1 = x + (s.tower_height - x) * (j + 1) / sub;
        above += 0.5 * (m.at(a0 / s.tower_height) + m.at(a1 / s.tower_height)) * (a1 - a0);
      }
      tower.preload_x.push_back(x);
      tower.preload.push_back(-s.gravity * (top + above));
    }
  }
  a.beams.push_back(tower);
  for (int b = 0; b < s.blades; ++b) {
    Eigen::Matrix3d ax;
    ax << g.x[static_cast<std::size_t>(b)], g.y[static_cast<std::size_t>(b)],
        g.z[static_cast<std::size_t>(b)];
    PlacedBeam pb{
        "blade" + std::to_string(b + 1), s.blade, g.root[static_cast<std::size_t>(b)], ax, {}, {}};
    pb.model.elements = o.blade_elements;
    pb.model.pitch =
        b < static_cast<int>(s.pitch.size()) ? -s.pitch[static_cast<std::size_t>(b)] : 0.0;
    a.beams.push_back(pb);
  }
  // Joints.
  a.joints.push_back(
      {"base", JointKind::rigid, "ground", "tower", Vec3::Zero(), Vec3::UnitX(), 0, 0, false});
  a.joints.push_back({"yaw", JointKind::revolute, "tower", "nacelle", g.top, Vec3::UnitZ(),
                      s.yaw_stiffness, s.yaw_damping, false});
  a.joints.push_back(
      {"lss_bearing", JointKind::revolute, "nacelle", "gear_in", g.apex, g.d, 0, 0, false});
  a.joints.push_back({"drivetrain", JointKind::revolute, "gear_in", "hub", g.apex, g.d,
                      s.drivetrain_stiffness, s.drivetrain_damping, false});
  a.joints.push_back(
      {"hss_bearing", JointKind::revolute, "nacelle", "generator", g.apex, g.d, 0, 0, o.brake});
  a.gears.push_back({"gearbox", "lss_bearing", "hss_bearing", s.gear_ratio});
  for (int b = 0; b < s.blades; ++b)
    a.joints.push_back({"root" + std::to_string(b + 1), JointKind::rigid, "hub",
                        "blade" + std::to_string(b + 1), g.root[static_cast<std::size_t>(b)],
                        Vec3::UnitX(), 0, 0, false});
  return a;
}

std::vector<NamedMode> turbine_modes(const AssembledStructure& st, const TurbineSpec& s,
                                     const TurbineOptions& o, int count) {
  const Geometry g = geometry(s, o.azimuth);
  const auto modes = assembly_modes(st, count);
  auto comp = [&](const std::string& nm) {
    for (std::size_t i = 0; i < st.components.size(); ++i)
      if (st.components[i].name == nm) return i;
    throw NumericalError("turbine: no component " + nm);
  };
  const Matrix top = st.point_motion("tower", g.top);
  std::vector<Matrix> tips;
  for (int b = 0; b < s.blades; ++b)
    tips.push_back(st.point_motion(
        "blade" + std::to_string(b + 1),
        g.root[static_cast<std::size_t>(b)] + s.blade.length * g.x[static_cast<std::size_t>(b)]));
  std::map<std::string, int> seen;
  std::vector<NamedMode> out;
  for (const AssemblyMode& m : modes) {
    NamedMode nm;
    nm.mode = m;
    nm.frequency_hz = m.frequency / (2.0 * std::numbers::pi);
    double blade_e = 0;
    for (int b = 0; b < s.blades; ++b)
      blade_e += m.energy_fraction[comp("blade" + std::to_string(b + 1))];
    std::string kind;
    if (blade_e < 0.5) {
      const Vec3 u = (top * m.shape).head<3>();
      kind = std::abs(u.x()) >= std::abs(u.y()) ? "tower fore-aft" : "tower side-side";
    } else {
      std::vector<double> flap, edge;
      double f2 = 0, e2 = 0;
      for (int b = 0; b < s.blades; ++b) {
        const Vec3 u = (tips[static_cast<std::size_t>(b)] * m.shape).head<3>();
        flap.push_back(u.dot(g.z[static_cast<std::size_t>(b)]));
        edge.push_back(u.dot(g.y[static_cast<std::size_t>(b)]));
        f2 += flap.back() * flap.back();
        e2 += edge.back() * edge.back();
      }
      const bool is_flap = f2 >= e2;
      const auto& a = is_flap ? flap : edge;
      double sum = 0, abs_sum = 0, pc = 0, ps = 0;
      for (int b = 0; b < s.blades; ++b) {
        const double psi = 2.0 * std::numbers::pi * b / s.blades;
        sum += a[static_cast<std::size_t>(b)];
        abs_sum += std::abs(a[static_cast<std::size_t>(b)]);
        pc += a[static_cast<std::size_t>(b)] * std::cos(psi);
        ps += a[static_cast<std::size_t>(b)] * std::sin(psi);
      }
      const bool collective = s.blades == 1 || std::abs(sum) > 0.8 * abs_sum;
      if (collective)
        // The lowest collective edge mode is the drivetrain torsion (rotor against the shaft
        // spring); the higher ones are blade collective edge modes.
        kind = is_flap ? "blade collective flap"
                       : (seen.count("drivetrain") ? "blade collective edge" : "drivetrain");
      else {
        const double az = std::cos(o.azimuth) * pc - std::sin(o.azimuth) * ps;  // blade 1 up
        const double bz = std::sin(o.azimuth) * pc + std::cos(o.azimuth) * ps;
        kind = std::string("blade asymmetric ") + (is_flap ? "flap" : "edge") +
               (std::abs(az) >= std::abs(bz) ? ", pitch" : ", yaw");
      }
    }
    const int k = ++seen[kind];
    static const char* ord[] = {"1st", "2nd", "3rd"};
    nm.name = (k <= 3 ? std::string(ord[k - 1]) : std::to_string(k) + "th") + " " + kind;
    out.push_back(std::move(nm));
  }
  return out;
}

}  // namespace ase
