#include "asekit/rotor/rotor_file.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <optional>
#include <sstream>

#include "asekit/core/error.hpp"
#include "asekit/io/document.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/structure/beam_file.hpp"

namespace ase {

namespace fs = std::filesystem;

namespace {

// Access by JSON pointer to a rotor file read with io/document.hpp: every error is the one
// message format "file:line:col: key '/a/b': ...".
struct Reader {
  Document doc;

  // The node at `pointer` ("" = the top level); nullopt when a step is missing or null.
  std::optional<Node> find(const std::string& pointer) const {
    Node n = doc.root();
    std::size_t pos = 1;
    while (pos <= pointer.size() && !pointer.empty()) {
      const std::size_t end = std::min(pointer.find('/', pos), pointer.size());
      const std::string step = pointer.substr(pos, end - pos);
      pos = end + 1;
      if (n.is_list()) {
        const bool digits =
            !step.empty() && step.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || std::stoul(step) >= n.size()) return std::nullopt;
        n = n[static_cast<std::size_t>(std::stoul(step))];
      } else if (n.is_mapping()) {
        n = n[std::string_view(step)];
      } else {
        return std::nullopt;
      }
    }
    if (!n.exists()) return std::nullopt;
    return n;
  }
  // The node at `pointer`, or the deepest enclosing node that exists (for messages).
  Node near(std::string pointer) const {
    while (true) {
      if (auto n = find(pointer)) return *n;
      if (pointer.empty()) return doc.root();
      pointer = pointer.substr(0, pointer.rfind('/'));
    }
  }
  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
    const Node n = near(pointer);
    if (n.pointer() == pointer) n.fail(what);
    n.fail("key '" + pointer.substr(n.pointer().size() + 1) + "': " + what);
  }
  double number(const std::string& pointer, double fallback) const {
    const auto n = find(pointer);
    return n ? n->number() : fallback;
  }
  int integer(const std::string& pointer, int fallback) const {
    const auto n = find(pointer);
    return n ? n->integer() : fallback;
  }
  /// A size key, bounded by a limit of core/limits.hpp (Node::count).
  int count(const std::string& pointer, int fallback, SizeLimit which, int lo = 1) const {
    const auto n = find(pointer);
    return n ? n->count(which, lo) : fallback;
  }
  std::string text(const std::string& pointer, const std::string& fallback) const {
    const auto n = find(pointer);
    return n ? n->text() : fallback;
  }
  bool boolean(const std::string& pointer, bool fallback) const {
    const auto n = find(pointer);
    return n ? n->boolean() : fallback;
  }
};

void check_keys(const Reader& r, const std::string& pointer,
                const std::vector<std::string>& known) {
  const auto n = r.find(pointer);
  if (!n) return;
  if (!n->is_mapping()) n->fail_expected("a mapping");
  n->keys(known);
}

std::vector<double> number_list(const Reader& r, const std::string& ptr) {
  const auto v = r.find(ptr);
  if (!v) r.fail(ptr, "found nothing, expected a non-empty list of numbers");
  if (!v->is_list() || v->size() == 0) v->fail_expected("a non-empty list of numbers");
  return v->numbers();
}

// rotor.airfoil: alpha_deg [n], mach [m] (optional, default [0]), cl/cd/cm: m rows of n values
// (a single row may be given without the outer list when there is one Mach number).
AirfoilTable read_airfoil(const Reader& r, const std::string& ptr) {
  AirfoilTable a;
  for (double d : number_list(r, ptr + "/alpha_deg"))
    a.alpha.push_back(d * std::numbers::pi / 180.0);
  a.mach = r.find(ptr + "/mach") ? number_list(r, ptr + "/mach") : std::vector<double>{0.0};
  const auto rows = static_cast<Eigen::Index>(a.mach.size()),
             cols = static_cast<Eigen::Index>(a.alpha.size());
  auto table = [&](const std::string& key) {
    const std::string p = ptr + "/" + key;
    const auto v = r.find(p);
    if (!v) r.fail(p, "found nothing, expected a list of rows, one per Mach number");
    if (!v->is_list()) v->fail_expected("a list of rows, one per Mach number");
    const bool flat = v->size() > 0 && !(*v)[std::size_t{0}].is_list();
    if ((flat ? 1 : static_cast<Eigen::Index>(v->size())) != rows)
      r.fail(p, "found " + std::to_string(flat ? 1 : v->size()) +
                    " rows, expected one per Mach number (" + std::to_string(rows) + ")");
    Matrix m(rows, cols);
    for (Eigen::Index i = 0; i < rows; ++i) {
      const std::string rp = flat ? p : p + "/" + std::to_string(i);
      const std::vector<double> row = number_list(r, rp);
      if (static_cast<Eigen::Index>(row.size()) != cols)
        r.fail(rp, "found " + std::to_string(row.size()) + " values, expected one per alpha (" +
                       std::to_string(cols) + ")");
      for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = row[static_cast<size_t>(j)];
    }
    return m;
  };
  a.cl = table("cl");
  a.cd = table("cd");
  a.cm = table("cm");
  try {
    a.validate();
  } catch (const InputError& e) {
    r.fail(ptr, e.what());
  }
  return a;
}

// rotor.blades.elastic: {beam: FILE (relative to the model file), flap_modes, lag_modes}.
void read_elastic_blades(const Reader& r, RotorParameters& p) {
  const std::string ptr = "/rotor/blades/elastic";
  for (const char* k :
       {"lag", "flap_spring", "flap_damper", "lag_spring", "lag_damper", "blade_mass_per_length"})
    if (r.find(std::string("/rotor/") + k))
      r.fail(std::string("/rotor/") + k,
             "a rigid-blade setting; elastic blades (rotor/blades/elastic) take the mass, "
             "the root springs and the lag motion from the beam model");
  const std::string beam = r.text(ptr + "/beam", "");
  if (beam.empty())
    r.fail(ptr + "/beam",
           "missing; expected the beam model file (kind structure, docs/structure.md)");
  const fs::path file =
      fs::path(beam).is_absolute() ? fs::path(beam) : r.doc.path().parent_path() / beam;
  if (!fs::exists(file)) r.fail(ptr + "/beam", "file '" + file.string() + "' not found");
  auto spec = std::make_shared<ElasticBladeSpec>();
  spec->beam = std::make_shared<const BeamModel>(read_beam_file(file).beam);
  spec->source = file.string();
  // Bounded above by the limit; below by the blade's own check (its message names the minimum).
  spec->flap_modes = r.count(ptr + "/flap_modes", 1, SizeLimit::signals, INT_MIN);
  spec->lag_modes = r.count(ptr + "/lag_modes", 0, SizeLimit::signals, INT_MIN);
  if (spec->flap_modes < 0)
    r.fail(ptr + "/flap_modes", "found " + std::to_string(spec->flap_modes) + ", expected >= 0");
  if (spec->lag_modes < 0)
    r.fail(ptr + "/lag_modes", "found " + std::to_string(spec->lag_modes) + ", expected >= 0");
  if (spec->flap_modes + spec->lag_modes < 1)
    r.fail(ptr, "no modes; expected flap_modes + lag_modes >= 1");
  // The blade spans the beam: radius = hinge_offset + beam length (given or implied).
  const double span = spec->beam->length, tip = p.hinge_offset + span;
  if (!r.find("/rotor/radius"))
    p.radius = tip;
  else if (std::abs(p.radius - tip) > 1e-9 * tip)
    r.fail("/rotor/radius", "found " + format_double(p.radius) +
                                " m, expected hinge_offset + beam length = " + format_double(tip) +
                                " m (or leave it out)");
  p.elastic = spec;
}

// Rotor parameters that can be trim variables (with the file's trim.variables, beside the
// inputs), in the order of TrimParameters::names.
struct TrimParameterField {
  const char* name;
  double RotorParameters::*field;
  bool helicopter_only;  // sets how the freestream meets the disk; a wind turbine has wind and yaw
};
const std::vector<TrimParameterField>& rotor_trim_parameter_fields() {
  static const std::vector<TrimParameterField> fields{
      {"shaft_angle", &RotorParameters::shaft_angle, true}};
  return fields;
}

// Sets the trim parameters (TrimParameters::names' order) in `rotor`.
void set_trim_parameters(RotorParameters& rotor, const Vector& values) {
  const auto& fields = rotor_trim_parameter_fields();
  for (size_t i = 0; i < fields.size(); ++i)
    rotor.*fields[i].field = values(static_cast<Eigen::Index>(i));
}

TrimParameters rotor_trim_parameters(const RotorParameters& rotor) {
  TrimParameters t;
  const auto& fields = rotor_trim_parameter_fields();
  t.start.resize(static_cast<Eigen::Index>(fields.size()));
  for (size_t i = 0; i < fields.size(); ++i) {
    t.names.push_back(fields[i].name);
    t.start(static_cast<Eigen::Index>(i)) = rotor.*fields[i].field;
  }
  t.build = [rotor](const Vector& values) {
    RotorParameters p = rotor;
    set_trim_parameters(p, values);
    return std::make_unique<RotorModel>(p);
  };
  return t;
}

}  // namespace

std::vector<std::string> airfoil_coverage_warnings(const RotorTrim& rt, int max_lines) {
  std::vector<std::string> out;
  if (!rt.rotor.airfoil || rt.trim.orbit.empty()) return out;
  const RotorModel model(rt.rotor);
  const auto issues =
      model.airfoil_coverage(rt.trim.orbit, rt.trim.u, Vector::Zero(model.num_disturbances()));
  const double deg = 180.0 / std::numbers::pi;
  for (size_t i = 0; i < issues.size() && static_cast<int>(i) < max_lines; ++i) {
    const auto& c = issues[i];
    std::ostringstream o;
    o << std::setprecision(4) << "airfoil table does not cover alpha = " << c.alpha * deg
      << " deg, Mach " << c.mach << " at r/R = " << c.station << ", azimuth " << c.azimuth * deg
      << " deg (blade " << c.blade << "); the end values of the table are used";
    out.push_back(o.str());
  }
  if (static_cast<int>(issues.size()) > max_lines)
    out.push_back(std::to_string(issues.size() - static_cast<size_t>(max_lines)) +
                  " more sections outside the airfoil table");
  return out;
}

bool is_rotor_file(const fs::path& path) {
  const auto ext = path.extension().string();
  if (ext != ".yaml" && ext != ".yml") return false;
  const Node root = Document::load(path).root();
  return root.is_mapping() && root["kind"].is_scalar() && root["kind"].text() == "rotor";
}

RotorSpec read_rotor_spec(const fs::path& path) {
  const Reader r{Document::load(path)};
  if (!r.doc.root().is_mapping()) r.doc.root().fail_expected("a mapping with 'kind: rotor'");
  r.doc.require_kind("rotor", "a rotor model");
  check_keys(r, "",
             {"asekit", "kind", "name", "description", "rotor", "operating_point", "controls",
              "trim", "linearize"});
  check_keys(r, "/rotor",
             {"num_blades",
              "radius",
              "hinge_offset",
              "blade_mass_per_length",
              "flap_spring",
              "flap_damper",
              "lag",
              "lag_spring",
              "lag_damper",
              "chord",
              "lift_slope",
              "profile_drag",
              "twist",
              "tip_loss",
              "individual_pitch",
              "aero",
              "quadrature_points",
              "hub",
              "airfoil",
              "speed_of_sound",
              "shaft",
              "hub_inertia",
              "drivetrain",
              "blades"});
  check_keys(r, "/rotor/shaft",
             {"pivot_distance", "inertia_roll", "inertia_pitch", "spring_roll", "spring_pitch",
              "damper_roll", "damper_pitch"});
  check_keys(r, "/rotor/drivetrain", {"drive_inertia", "shaft_stiffness", "shaft_damping"});
  check_keys(r, "/rotor/blades", {"elastic"});
  check_keys(r, "/rotor/blades/elastic", {"beam", "flap_modes", "lag_modes"});
  check_keys(r, "/rotor/airfoil", {"alpha_deg", "mach", "cl", "cd", "cm"});
  check_keys(r, "/rotor/hub", {"mass", "spring_x", "spring_y", "damper_x", "damper_y"});
  check_keys(r, "/operating_point",
             {"rotor_speed", "advance_ratio", "inflow_ratio", "inflow", "shaft_angle",
              "air_density", "wind_speed", "wind_shear", "hub_height", "yaw", "axial_induction"});
  check_keys(r, "/trim", {"variables", "targets", "steps_per_rev", "max_iterations", "tolerance"});
  check_keys(r, "/linearize", {"azimuths", "aliasing_tolerance"});
  RotorSpec s;
  s.source = path;
  s.name = r.text("/name", path.stem().string());
  RotorParameters& p = s.rotor;
  p.num_blades = r.count("/rotor/num_blades", p.num_blades, SizeLimit::elements);
  p.radius = r.number("/rotor/radius", p.radius);
  p.hinge_offset = r.number("/rotor/hinge_offset", p.hinge_offset);
  p.blade_mass_per_length = r.number("/rotor/blade_mass_per_length", p.blade_mass_per_length);
  p.flap_spring = r.number("/rotor/flap_spring", p.flap_spring);
  p.flap_damper = r.number("/rotor/flap_damper", p.flap_damper);
  p.lag = r.boolean("/rotor/lag", p.lag);
  p.lag_spring = r.number("/rotor/lag_spring", p.lag_spring);
  p.lag_damper = r.number("/rotor/lag_damper", p.lag_damper);
  p.chord = r.number("/rotor/chord", p.chord);
  p.lift_slope = r.number("/rotor/lift_slope", p.lift_slope);
  p.profile_drag = r.number("/rotor/profile_drag", p.profile_drag);
  p.twist = r.number("/rotor/twist", p.twist);
  p.tip_loss = r.number("/rotor/tip_loss", p.tip_loss);
  p.individual_pitch = r.boolean("/rotor/individual_pitch", p.individual_pitch);
  p.quadrature_points =
      r.count("/rotor/quadrature_points", p.quadrature_points, SizeLimit::elements);
  const std::string aero = r.text("/rotor/aero", "linear");
  if (aero == "linear")
    p.aero = BladeAero::linear;
  else if (aero == "nonlinear")
    p.aero = BladeAero::nonlinear;
  else
    r.fail("/rotor/aero", "found '" + aero + "', expected linear or nonlinear");
  p.speed_of_sound = r.number("/rotor/speed_of_sound", p.speed_of_sound);
  if (r.find("/rotor/airfoil"))
    p.airfoil = std::make_shared<const AirfoilTable>(read_airfoil(r, "/rotor/airfoil"));
  if (r.find("/rotor/blades/elastic")) read_elastic_blades(r, p);
  if (r.find("/rotor/hub")) {
    p.hub = true;
    p.hub_mass = r.number("/rotor/hub/mass", 0.0);
    p.hub_spring_x = r.number("/rotor/hub/spring_x", 0.0);
    p.hub_spring_y = r.number("/rotor/hub/spring_y", p.hub_spring_x);
    p.hub_damper_x = r.number("/rotor/hub/damper_x", 0.0);
    p.hub_damper_y = r.number("/rotor/hub/damper_y", p.hub_damper_x);
  }
  // Shaft pitch and roll about a pivot below the hub (docs/rotor.md, "Shaft pitch and roll").
  if (r.find("/rotor/shaft")) {
    p.shaft_tilt = true;
    p.pivot_distance = r.number("/rotor/shaft/pivot_distance", 0.0);
    p.body_inertia_roll = r.number("/rotor/shaft/inertia_roll", 0.0);
    p.body_inertia_pitch = r.number("/rotor/shaft/inertia_pitch", p.body_inertia_roll);
    p.shaft_spring_roll = r.number("/rotor/shaft/spring_roll", 0.0);
    p.shaft_spring_pitch = r.number("/rotor/shaft/spring_pitch", p.shaft_spring_roll);
    p.shaft_damper_roll = r.number("/rotor/shaft/damper_roll", 0.0);
    p.shaft_damper_pitch = r.number("/rotor/shaft/damper_pitch", p.shaft_damper_roll);
  }
  p.hub_inertia = r.number("/rotor/hub_inertia", p.hub_inertia);
  // Rotor speed DOF; with drive_inertia a second inertia behind a torsional shaft.
  if (r.find("/rotor/drivetrain")) {
    p.rotor_speed_dof = true;
    if (r.find("/rotor/drivetrain/drive_inertia")) {
      p.drivetrain = true;
      p.drive_inertia = r.number("/rotor/drivetrain/drive_inertia", 0.0);
      p.shaft_stiffness = r.number("/rotor/drivetrain/shaft_stiffness", 0.0);
      p.shaft_damping = r.number("/rotor/drivetrain/shaft_damping", 0.0);
    } else {
      for (const char* k : {"shaft_stiffness", "shaft_damping"})
        if (r.find(std::string("/rotor/drivetrain/") + k))
          r.fail(std::string("/rotor/drivetrain/") + k,
                 "a drive-shaft setting; give rotor.drivetrain.drive_inertia (the engine or "
                 "generator) too");
    }
  }
  p.rotor_speed = r.number("/operating_point/rotor_speed", p.rotor_speed);
  p.advance_ratio = r.number("/operating_point/advance_ratio", p.advance_ratio);
  p.inflow_ratio = r.number("/operating_point/inflow_ratio", p.inflow_ratio);
  p.shaft_angle = r.number("/operating_point/shaft_angle", p.shaft_angle);
  p.air_density = r.number("/operating_point/air_density", p.air_density);
  // Wind-turbine mode: set by the wind speed (docs/rotor.md, "Wind turbines").
  if (r.find("/operating_point/wind_speed")) {
    p.wind_turbine = true;
    p.wind_speed = r.number("/operating_point/wind_speed", 0.0);
  }
  for (const char* k : {"wind_shear", "hub_height", "yaw", "axial_induction"})
    if (!p.wind_turbine && r.find(std::string("/operating_point/") + k))
      r.fail(std::string("/operating_point/") + k,
             "a wind-turbine setting; give operating_point.wind_speed too");
  p.wind_shear = r.number("/operating_point/wind_shear", p.wind_shear);
  p.hub_height = r.number("/operating_point/hub_height", p.hub_height);
  p.yaw = r.number("/operating_point/yaw", p.yaw);
  p.axial_induction = r.number("/operating_point/axial_induction", p.axial_induction);
  const std::string inflow = r.text("/operating_point/inflow", "given");
  if (inflow == "given")
    s.inflow = InflowModel::given;
  else if (inflow == "momentum")
    s.inflow = InflowModel::momentum;
  else if (inflow == "pitt_peters")
    s.inflow = InflowModel::pitt_peters;
  else
    r.fail("/operating_point/inflow",
           "found '" + inflow + "', expected given, momentum or pitt_peters");
  if (s.inflow == InflowModel::pitt_peters && p.wind_turbine)
    r.fail("/operating_point/inflow",
           "pitt_peters is a helicopter inflow model; a wind turbine uses momentum");
  p.dynamic_inflow = s.inflow == InflowModel::pitt_peters;
  // The torque input of the rotor-speed DOF: set by the torque balance in the trim.
  const std::string torque_input = p.torque_input_name();
  for (const char* k : {"engine_torque", "generator_torque"}) {
    const std::string ptr = std::string("/controls/") + k;
    if (r.find(ptr) && !p.rotor_speed_dof)
      r.fail(ptr, "a torque input needs the rotor-speed DOF (rotor.drivetrain)");
    if (r.find(ptr) && k != torque_input)
      r.fail(ptr, std::string(p.wind_turbine ? "a wind turbine" : "a helicopter rotor") +
                      " takes " + torque_input);
  }
  std::vector<std::string> control_keys = {"theta0", "theta1c", "theta1s", "engine_torque",
                                           "generator_torque"};
  if (p.individual_pitch)
    for (int b = 1; b <= p.num_blades; ++b) control_keys.push_back("pitch_" + std::to_string(b));
  check_keys(r, "/controls", control_keys);
  const int first_pitch = p.rotor_speed_dof ? 4 : 3;
  s.controls = Vector::Zero(first_pitch + (p.individual_pitch ? p.num_blades : 0));
  s.controls(0) = r.number("/controls/theta0", 0.0);
  s.controls(1) = r.number("/controls/theta1c", 0.0);
  s.controls(2) = r.number("/controls/theta1s", 0.0);
  if (p.rotor_speed_dof) {
    s.controls(3) = r.number("/controls/" + torque_input, 0.0);
    s.trim_options.held_states = {{"rotor_azimuth", torque_input}};
  }
  if (p.individual_pitch)
    for (int b = 1; b <= p.num_blades; ++b)
      s.controls(first_pitch + b - 1) = r.number("/controls/pitch_" + std::to_string(b), 0.0);
  if (const auto v = r.find("/trim/variables")) {
    if (!v->is_list()) v->fail_expected("a list of input names");
    for (size_t i = 0; i < v->size(); ++i)
      s.trim_variables.push_back(r.text("/trim/variables/" + std::to_string(i), ""));
    for (size_t i = 0; i < v->size(); ++i)
      if (p.rotor_speed_dof && s.trim_variables[i] == torque_input)
        r.fail("/trim/variables/" + std::to_string(i),
               "found '" + torque_input +
                   "': with the rotor-speed DOF it is set by the torque balance "
                   "(the rotor azimuth held periodic); list only the other trim variables");
  }
  if (const auto v = r.find("/trim/targets")) {
    if (!v->is_mapping()) v->fail_expected("a mapping output: value");
    // In name order, as the reader before io/document.hpp gave them (numbers unchanged).
    std::vector<std::pair<std::string, Node>> targets = v->entries();
    std::stable_sort(targets.begin(), targets.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [k, val] : targets) s.trim_targets.push_back({k, val.number()});
  }
  s.trim_options.steps_per_rev =
      r.count("/trim/steps_per_rev", s.trim_options.steps_per_rev, SizeLimit::azimuths, 8);
  s.trim_options.max_iterations = r.integer("/trim/max_iterations", s.trim_options.max_iterations);
  s.trim_options.tolerance = r.number("/trim/tolerance", s.trim_options.tolerance);
  s.azimuths = r.count("/linearize/azimuths", s.azimuths, SizeLimit::azimuths, 2);
  if (s.azimuths < 2)
    r.fail("/linearize/azimuths", "found " + std::to_string(s.azimuths) + ", expected at least 2");
  s.aliasing_tolerance = r.number("/linearize/aliasing_tolerance", s.aliasing_tolerance);
  if (!(s.aliasing_tolerance > 0))
    r.fail("/linearize/aliasing_tolerance",
           "found " + format_double(s.aliasing_tolerance) + ", expected a positive number");
  std::unique_ptr<RotorModel> probe;
  try {
    p.validate();
    probe = std::make_unique<RotorModel>(p);
    for (const auto& tt : s.trim_targets)
      require_signal(probe->outputs(), tt.output, "trim target (output)");
  } catch (const InputError& e) {
    throw InputError(path.string() + ": " + e.what());
  }
  // Trim variables: inputs, or the rotor parameters of rotor_trim_parameter_fields().
  for (size_t i = 0; i < s.trim_variables.size(); ++i) {
    const std::string &v = s.trim_variables[i], ptr = "/trim/variables/" + std::to_string(i);
    if (find_signal(probe->inputs(), v) >= 0) continue;
    std::string expected;
    for (const auto& in : probe->inputs()) expected += in.name + ", ";
    bool parameter = false;
    for (const auto& f : rotor_trim_parameter_fields()) {
      if (f.helicopter_only && p.wind_turbine) {
        if (v == f.name)
          r.fail(ptr, "found '" + v +
                          "', a helicopter-rotor trim variable (a wind turbine's freestream is "
                          "set by wind_speed and yaw)");
        continue;
      }
      parameter = parameter || v == f.name;
      expected += std::string("the parameter ") + f.name + ", ";
    }
    if (!parameter)
      r.fail(ptr, "found '" + v + "', expected one of " + expected.substr(0, expected.size() - 2));
  }
  if (s.trim_variables.size() != s.trim_targets.size())
    r.fail("/trim", std::to_string(s.trim_variables.size()) + " variables for " +
                        std::to_string(s.trim_targets.size()) + " targets; they must be as many");
  return s;
}

namespace {

// The operating-point parameters of a rotor spec: one table for --at (apply_override) and the
// re-linearizer's parameter list and nominal point (rotor_operating_parameters).
struct OperatingField {
  const char* name;
  const char* alias;  // also accepted by --at (the model-file key), or nullptr
  const char* unit;
  double& (*value)(RotorSpec&);
  bool (*applies)(const RotorParameters&);
};

bool always(const RotorParameters&) { return true; }
bool turbine(const RotorParameters& p) { return p.wind_turbine; }

const std::vector<OperatingField>& operating_fields() {
  static const std::vector<OperatingField> fields{
      {"rotor_speed", nullptr, "rad/s", [](RotorSpec& s) -> double& { return s.rotor.rotor_speed; },
       always},
      {"advance_ratio", nullptr, "", [](RotorSpec& s) -> double& { return s.rotor.advance_ratio; },
       always},
      {"inflow_ratio", nullptr, "", [](RotorSpec& s) -> double& { return s.rotor.inflow_ratio; },
       always},
      {"shaft_angle", nullptr, "rad", [](RotorSpec& s) -> double& { return s.rotor.shaft_angle; },
       always},
      {"rho", "air_density", "kg/m^3", [](RotorSpec& s) -> double& { return s.rotor.air_density; },
       always},
      {"theta0", nullptr, "rad", [](RotorSpec& s) -> double& { return s.controls(0); }, always},
      {"theta1c", nullptr, "rad", [](RotorSpec& s) -> double& { return s.controls(1); }, always},
      {"theta1s", nullptr, "rad", [](RotorSpec& s) -> double& { return s.controls(2); }, always},
      {"engine_torque", nullptr, "N*m", [](RotorSpec& s) -> double& { return s.controls(3); },
       [](const RotorParameters& p) { return p.rotor_speed_dof && !p.wind_turbine; }},
      {"generator_torque", nullptr, "N*m", [](RotorSpec& s) -> double& { return s.controls(3); },
       [](const RotorParameters& p) { return p.rotor_speed_dof && p.wind_turbine; }},
      {"wind_speed", nullptr, "m/s", [](RotorSpec& s) -> double& { return s.rotor.wind_speed; },
       turbine},
      {"wind_shear", nullptr, "", [](RotorSpec& s) -> double& { return s.rotor.wind_shear; },
       turbine},
      {"yaw", nullptr, "rad", [](RotorSpec& s) -> double& { return s.rotor.yaw; }, turbine},
      {"axial_induction", nullptr, "",
       [](RotorSpec& s) -> double& { return s.rotor.axial_induction; }, turbine},
  };
  return fields;
}

}  // namespace

OperatingPoint rotor_operating_parameters(const RotorSpec& spec) {
  RotorSpec copy = spec;  // the accessors hand out references
  OperatingPoint op;
  for (const OperatingField& f : operating_fields())
    if (f.applies(spec.rotor)) op.set(f.name, f.value(copy), f.unit);
  return op;
}

void apply_override(RotorSpec& s, const std::string& name, double v) {
  if (name == "azimuths") {
    if (!(v >= 2) || v != std::floor(v))
      throw InputError("--at: azimuths = " + format_double(v) + ", expected a whole number >= 2");
    s.azimuths = static_cast<int>(v);
    return;
  }
  std::string known;
  for (const OperatingField& f : operating_fields()) {
    if (!f.applies(s.rotor)) continue;
    if (name == f.name || (f.alias && name == f.alias)) {
      f.value(s) = v;
      s.rotor.validate();
      return;
    }
    known += std::string(f.name) + (f.alias ? std::string(" (or ") + f.alias + ")" : "") + ", ";
  }
  throw InputError("--at: unknown parameter '" + name + "'; this rotor model takes " + known +
                   "azimuths");
}

Vector orbit_output_averages(const NonlinearModel& model, const TrimResult& trim,
                             const Vector& disturbance) {
  const Vector w =
      disturbance.size() > 0 ? disturbance : Vector(Vector::Zero(model.num_disturbances()));
  const auto n = static_cast<double>(trim.orbit.size());
  Vector sum = Vector::Zero(model.num_outputs()), y;
  for (size_t k = 0; k < trim.orbit.size(); ++k) {
    model.evaluate(model.period() * static_cast<double>(k) / n, trim.orbit[k], trim.u, w, nullptr,
                   &y);
    sum += y;
  }
  return sum / n;
}

RotorTrim trim_rotor(const RotorSpec& spec) {
  RotorTrim out;
  out.rotor = spec.rotor;
  Vector x_guess;
  Vector u = spec.controls;
  if (spec.inflow == InflowModel::pitt_peters) {
    out.rotor.dynamic_inflow = true;
    const RotorModel probe(out.rotor);
    // Start the inflow away from zero, where the mass-flow parameter vanishes in hover.
    x_guess = Vector::Zero(static_cast<Eigen::Index>(probe.states().size()));
    x_guess(2 * probe.num_dofs()) = 0.05;
  }
  // A start away from zero inflow (the momentum equation divides by sqrt(mu^2 + lambda^2)).
  const bool turbine = out.rotor.wind_turbine;
  if (!turbine && spec.inflow == InflowModel::momentum && out.rotor.inflow_ratio <= 0.0)
    out.rotor.inflow_ratio = 0.05;
  double unknown_prev = 0.0, h_prev = 0.0;
  for (int it = 0; it < 60; ++it) {
    RotorModel model(out.rotor);
    // Trimmed parameters (the shaft angle): the model is rebuilt from a copy of these settings.
    const TrimParameters params = rotor_trim_parameters(out.rotor);
    const Vector w = Vector::Zero(model.num_disturbances());
    out.trim = trim_periodic(model, u, w, spec.trim_variables, spec.trim_targets, spec.trim_options,
                             x_guess, &params);
    set_trim_parameters(out.rotor, out.trim.parameters);
    out.inflow_iterations = it + 1;
    out.newton_iterations += static_cast<int>(out.trim.history.size()) - 1;
    if (spec.inflow != InflowModel::momentum || !out.trim.converged) return out;
    // Momentum theory (helicopter: Glauert's forward-flight form; wind turbine: axial momentum
    // CT = 4 a (1 - a) with CT = T_downwind / (rho pi R^2 V^2 / 2)); thrust and CT are trimmed
    // period averages.
    const Vector averages = orbit_output_averages(model, out.trim);
    const double CT = averages(find_signal(model.outputs(), "CT")),
                 thrust = averages(find_signal(model.outputs(), "thrust"));
    double& unknown = turbine ? out.rotor.axial_induction : out.rotor.inflow_ratio;
    double target = 0.0;
    if (turbine) {
      const double R = out.rotor.radius, V = out.rotor.wind_speed;
      const double ct_wt =
          -thrust / (0.5 * out.rotor.air_density * std::numbers::pi * R * R * V * V);
      // Beyond CT = 0.96 (a = 0.4) momentum theory no longer holds (turbulent wake state): capped.
      target = 0.5 * (1.0 - std::sqrt(1.0 - std::clamp(ct_wt, 0.0, 0.96)));
    } else {
      const double mu = out.rotor.advance_ratio, lam = out.rotor.inflow_ratio;
      target = mu * std::tan(out.rotor.shaft_angle) +
               CT / (2.0 * std::sqrt(mu * mu + lam * lam + 1e-300));
    }
    // Fixed point unknown = target(unknown): a relaxed step first, then secant steps on
    // h = target - unknown (relaxed again when the secant is not usable).
    const double h = target - unknown;
    double next = unknown + 0.5 * h;
    if (it > 0 && std::abs(h - h_prev) > 1e-14 * std::max(1.0, std::abs(h))) {
      const double secant = unknown - h * (unknown - unknown_prev) / (h - h_prev);
      if (std::isfinite(secant)) next = secant;
    }
    if (std::abs(h) < 1e-11 * std::max(1.0, std::abs(unknown))) return out;
    unknown_prev = unknown;
    h_prev = h;
    unknown = next;
    x_guess = out.trim.x0;
    u = out.trim.u;
  }
  out.trim.converged = false;
  out.trim.message = turbine ? "momentum induction did not converge in 60 iterations (a = " +
                                   std::to_string(out.rotor.axial_induction) + ")"
                             : "momentum inflow did not converge in 60 iterations (lambda = " +
                                   std::to_string(out.rotor.inflow_ratio) + ")";
  return out;
}

}  // namespace ase
