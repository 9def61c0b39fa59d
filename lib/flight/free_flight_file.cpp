#include "asekit/flight/free_flight_file.hpp"

#include <algorithm>
#include <cctype>

#include "asekit/core/error.hpp"
#include "asekit/io/document.hpp"
#include "asekit/rotor/rotor_file.hpp"

namespace ase {

namespace {

Eigen::Vector3d vec3(const Node& n, const Eigen::Vector3d& fallback) {
  if (!n.exists()) return fallback;
  const std::vector<double> v = n.numbers();
  if (v.size() != 3) n.fail_expected("a list of 3 numbers (x, y, z in body axes)");
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace

bool is_free_flight_file(const std::filesystem::path& path) {
  try {
    return file_kind(path, "") == "free_flight";
  } catch (const Error&) {
    return false;
  }
}

FreeFlightSpec read_free_flight_spec(const std::filesystem::path& path) {
  const Document doc = Document::load(path);
  doc.require_kind("free_flight", "a free-flight model file");
  const Node root = doc.root();
  root.keys({"kind", "name", "gravity", "airframe", "rotors", "mixing", "condition", "trim"});
  FreeFlightSpec s;
  s.source = path;
  s.name = root["name"].text_or(path.stem().string());
  FlightVehicle& v = s.vehicle;
  v.name = s.name;
  v.gravity = root["gravity"].number_or(v.gravity);
  const Node af = root["airframe"];
  af.keys({"mass", "cg", "inertia"});
  v.airframe.name = "airframe";
  v.airframe.mass = af["mass"].number();
  v.airframe.cg = vec3(af["cg"], Eigen::Vector3d::Zero());
  v.airframe.inertia = af["inertia"].matrix(3, 3);
  const Node rotors = root["rotors"];
  if (!rotors.is_list() || rotors.size() == 0)
    rotors.fail_expected("a list of rotors (name, model, hub, shaft, azimuth_origin, direction)");
  for (const Node& rn : rotors.items()) {
    rn.keys({"name", "model", "hub", "shaft", "azimuth_origin", "direction"});
    FlightRotor r;
    r.name = rn["name"].text();
    const bool identifier = !r.name.empty() &&
                            std::isalpha(static_cast<unsigned char>(r.name[0])) &&
                            std::all_of(r.name.begin(), r.name.end(), [](char ch) {
                              return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
                            });
    if (!identifier)
      rn["name"].fail_expected(
          "a name of letters, digits and '_' starting with a letter (it prefixes the rotor's "
          "operating-point entries, e.g. main_thrust)");
    for (const FlightRotor& other : v.rotors)
      if (other.name == r.name) rn["name"].fail_expected("a name no other rotor has");
    r.rotor = read_rotor_spec(rn["model"].path()).rotor;
    r.hub = vec3(rn["hub"], r.hub);
    r.shaft = vec3(rn["shaft"], r.shaft);
    r.azimuth_origin = vec3(rn["azimuth_origin"], r.azimuth_origin);
    const Node d = rn["direction"];
    r.direction = d.integer_or(1);
    if (r.direction != 1 && r.direction != -1)
      d.fail_expected("+1 (counter-clockwise about the shaft) or -1 (clockwise)");
    v.rotors.push_back(std::move(r));
  }
  const Node mx = root["mixing"];
  mx.keys({"gains", "offsets"});
  const auto n = 3 * static_cast<Eigen::Index>(v.rotors.size());
  v.mixing.gains = mx["gains"].matrix(n, 4);
  if (mx["offsets"].exists()) {
    const std::vector<double> o = mx["offsets"].numbers();
    if (static_cast<Eigen::Index>(o.size()) != n)
      mx["offsets"].fail_expected("a list of " + std::to_string(n) +
                                  " numbers (theta0, theta1c, theta1s of each rotor, rad)");
    v.mixing.offsets = Eigen::Map<const Vector>(o.data(), n);
  }
  try {
    v.validate();
  } catch (const InputError& e) {
    // Point at the airframe key the message is about; rotor and mixing checks name theirs.
    const std::string m = e.what();
    const bool inertia = m.find("airframe inertia") != std::string::npos,
               mass = m.find("airframe mass") != std::string::npos;
    (inertia ? af["inertia"] : mass ? af["mass"] : root).fail(m);
  }
  const Node c = root["condition"];
  c.keys({"speed", "flight_path_angle", "sideslip", "turn_rate"});
  FlightTrimSpec& t = s.trim;
  t.condition.speed = c["speed"].number_or(0);
  t.condition.flight_path_angle = c["flight_path_angle"].number_or(0);
  t.condition.sideslip = c["sideslip"].number_or(0);
  t.condition.turn_rate = c["turn_rate"].number_or(0);
  if (t.condition.turn_rate != 0 && t.condition.speed == 0)
    c["turn_rate"].fail_expected("0 at zero speed (a steady turn needs a speed)");
  const Node tr = root["trim"];
  tr.keys({"variables", "targets", "start", "max_iterations", "tolerance"});
  if (tr["variables"].exists()) t.variables = tr["variables"].texts();
  if (tr["targets"].exists()) t.targets = tr["targets"].texts();
  const Node st = tr["start"];
  st.keys({"collective", "longitudinal_cyclic", "lateral_cyclic", "pedal", "pitch", "roll"});
  for (int i = 0; i < 4; ++i)
    t.pilot_start(i) = st[pilot_control_signals()[static_cast<size_t>(i)].name].number_or(0);
  t.pitch_start = st["pitch"].number_or(0);
  t.roll_start = st["roll"].number_or(0);
  t.max_iterations = tr["max_iterations"].integer_or(t.max_iterations, 1, 1000);
  t.tolerance = tr["tolerance"].number_or(t.tolerance);
  if (t.targets.size() > t.variables.size())
    tr.fail(std::to_string(t.targets.size()) + " targets but " +
            std::to_string(t.variables.size()) +
            " variables, expected at most as many targets as variables");
  return s;
}

void apply_free_flight_override(FreeFlightSpec& s, const std::string& name, double value) {
  FreeFlightCondition& c = s.trim.condition;
  if (name == "speed")
    c.speed = value;
  else if (name == "flight_path_angle")
    c.flight_path_angle = value;
  else if (name == "sideslip")
    c.sideslip = value;
  else if (name == "turn_rate")
    c.turn_rate = value;
  else
    throw InputError("--at: unknown parameter '" + name +
                     "'; a free-flight model takes speed, flight_path_angle, sideslip, turn_rate");
}

ResultDocument free_flight_trim_report(const FreeFlightSpec& spec, const FreeFlightModel& model,
                                       const FlightTrim& t, const StabilityDerivatives* d) {
  ResultDocument doc;
  doc.tool = "ase-trim";
  doc.metadata = {{"model", spec.name}, {"converged", t.converged ? "true" : "false"}};
  if (!t.converged) doc.metadata.emplace_back("message", t.message);
  const std::string rad = "rad", ms = "m/s";
  ResultTable summary("summary", {{"quantity", ""}, {"value", ""}, {"unit", ""}});
  summary.add_row({std::string("speed"), t.condition.speed, ms});
  summary.add_row({std::string("flight_path_angle"), t.condition.flight_path_angle, rad});
  summary.add_row({std::string("sideslip"), t.condition.sideslip, rad});
  summary.add_row({std::string("turn_rate"), t.condition.turn_rate, std::string("rad/s")});
  summary.add_row({std::string("pitch"), t.state(7), rad});
  summary.add_row({std::string("roll"), t.state(6), rad});
  summary.add_row({std::string("u"), t.state(0), ms});
  summary.add_row({std::string("v"), t.state(1), ms});
  summary.add_row({std::string("w"), t.state(2), ms});
  summary.add_row({std::string("iterations"),
                   static_cast<long long>(t.history.empty() ? 0 : t.history.size() - 1),
                   std::string()});
  ResultTable controls("controls", {{"control", ""}, {"value", ""}, {"unit", ""}});
  for (int i = 0; i < 4; ++i)
    controls.add_row({pilot_control_signals()[static_cast<size_t>(i)].name, t.pilot(i), rad});
  const Vector rc = model.rotor_controls(t.pilot);
  const char* rn[3] = {"theta0", "theta1c", "theta1s"};
  const auto& rotors = model.vehicle().rotors;
  for (size_t i = 0; i < rotors.size(); ++i)
    for (int k = 0; k < 3; ++k)
      controls.add_row(
          {rotors[i].name + "_" + rn[k], rc(3 * static_cast<Eigen::Index>(i) + k), rad});
  ResultTable rt("rotors", {{"rotor", ""},
                            {"thrust", "N"},
                            {"torque", "N*m"},
                            {"advance_ratio", ""},
                            {"climb_inflow", ""},
                            {"induced_inflow", ""},
                            {"force_x", "N"},
                            {"force_y", "N"},
                            {"force_z", "N"},
                            {"moment_x", "N*m"},
                            {"moment_y", "N*m"},
                            {"moment_z", "N*m"}});
  for (size_t i = 0; i < rotors.size() && i < t.loads.rotors.size(); ++i) {
    const FlightRotorLoads& l = t.loads.rotors[i];
    const BodyLoads& b = t.loads.per_rotor[i];
    rt.add_row({rotors[i].name, l.thrust, l.torque, l.advance_ratio, l.climb_inflow,
                l.induced_inflow, b(0), b(1), b(2), b(3), b(4), b(5)});
  }
  ResultTable res("residuals", {{"target", ""}, {"value", ""}, {"unit", ""}});
  const char* tn[6] = {"X", "Y", "Z", "L", "M", "N"};
  for (int i = 0; i < 6; ++i)
    res.add_row({std::string(tn[i]), t.residual(i), std::string(i < 3 ? "N" : "N*m")});
  ResultTable hist("history", {{"iteration", ""}, {"residual", ""}});
  for (const FlightTrimIteration& h : t.history)
    hist.add_row({static_cast<long long>(h.iteration), h.residual});
  doc.tables = {summary, controls, rt, res, hist};
  if (d) doc.tables.push_back(derivative_table(model, *d));
  return doc;
}

}  // namespace ase
