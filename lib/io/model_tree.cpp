#include "asekit/io/model_tree.hpp"
#include <algorithm>

#include <cmath>

#include "asekit/core/error.hpp"
#include "asekit/io/matrix_file.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

using json = nlohmann::json;
namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Writing
// ---------------------------------------------------------------------------------------------
namespace {

json matrix_to_tree(const Matrix& m) {
  if (m.size() == 0) return json{{"rows", m.rows()}, {"cols", m.cols()}};
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

json signal_to_tree(const Signal& s) {
  json j{{"name", s.name}};
  if (!s.unit.empty()) j["unit"] = s.unit;
  if (!s.description.empty()) j["description"] = s.description;
  j["frame"] = std::string(to_string(s.frame));
  if (s.frame == Frame::rotating) j["blade"] = s.blade;
  if (s.derivative_order) j["derivative_order"] = s.derivative_order;
  if (s.kind != StateKind::none) j["kind"] = std::string(to_string(s.kind));
  return j;
}

json signals_to_tree(const SignalList& list) {
  json a = json::array();
  for (const auto& s : list) a.push_back(signal_to_tree(s));
  return a;
}

json op_to_tree(const OperatingPoint& op) {
  json params = json::array();
  for (const auto& p : op.parameters) {
    json e{{"name", p.name}, {"value", p.value}};
    if (!p.unit.empty()) e["unit"] = p.unit;
    params.push_back(std::move(e));
  }
  json info = json::array();
  for (const auto& [k, v] : op.info) info.push_back(json{{"key", k}, {"value", v}});
  return json{{"parameters", params}, {"info", info}};
}

json state_space_matrices(const StateSpace& s) {
  return json{{"A", matrix_to_tree(s.A())}, {"B", matrix_to_tree(s.B())},
              {"G", matrix_to_tree(s.G())}, {"C", matrix_to_tree(s.C())},
              {"D", matrix_to_tree(s.D())}, {"H", matrix_to_tree(s.H())}};
}

json state_space_signals(const StateSpace& s, json j) {
  j["states"] = signals_to_tree(s.states());
  j["inputs"] = signals_to_tree(s.inputs());
  j["disturbances"] = signals_to_tree(s.disturbances());
  j["outputs"] = signals_to_tree(s.outputs());
  return j;
}

}  // namespace

json model_to_tree(const AnyModel& model) {
  json j;
  j["asekit"] = model_schema_version;
  if (const auto* ss = std::get_if<StateSpace>(&model)) {
    j["kind"] = "state_space";
    j["operating_point"] = op_to_tree(ss->operating_point());
    j = state_space_signals(*ss, j);
    j["matrices"] = state_space_matrices(*ss);
  } else if (const auto* so = std::get_if<SecondOrderModel>(&model)) {
    SecondOrderModel m = *so;
    m.normalize();
    j["kind"] = "second_order";
    j["operating_point"] = op_to_tree(m.op);
    json dofs = signals_to_tree(m.dofs);
    for (size_t i = 0; i < m.dofs.size(); ++i)
      if (m.first_order[i]) dofs[i]["first_order"] = true;
    j["dofs"] = dofs;
    j["inputs"] = signals_to_tree(m.inputs);
    j["disturbances"] = signals_to_tree(m.disturbances);
    j["outputs"] = signals_to_tree(m.outputs);
    j["matrices"] = json{{"M", matrix_to_tree(m.M)},   {"Cd", matrix_to_tree(m.Cd)},
                         {"K", matrix_to_tree(m.K)},   {"F", matrix_to_tree(m.F)},
                         {"Fw", matrix_to_tree(m.Fw)}, {"Cq", matrix_to_tree(m.Cq)},
                         {"Cv", matrix_to_tree(m.Cv)}, {"Ca", matrix_to_tree(m.Ca)},
                         {"Du", matrix_to_tree(m.Du)}, {"Dw", matrix_to_tree(m.Dw)}};
  } else {
    const auto& p = std::get<PeriodicStateSpace>(model);
    j["kind"] = "periodic";
    j["rotor_speed"] = p.rotor_speed();
    j["operating_point"] = op_to_tree(p.reference().operating_point());
    j = state_space_signals(p.reference(), j);
    json samples = json::array();
    for (int k = 0; k < p.num_samples(); ++k) {
      json s{{"azimuth", p.azimuths()[static_cast<size_t>(k)]},
             {"matrices", state_space_matrices(p.sample(k))}};
      if (!(p.sample(k).operating_point() == p.reference().operating_point()))
        s["operating_point"] = op_to_tree(p.sample(k).operating_point());
      samples.push_back(std::move(s));
    }
    j["samples"] = samples;
  }
  return j;
}

// ---------------------------------------------------------------------------------------------
// Reading (io/document.hpp: every error is "file:line:col: key '/a/b': found X, expected Y")
// ---------------------------------------------------------------------------------------------
namespace {

const std::initializer_list<std::string_view> kSignalKeys = {
    "name", "unit", "description", "frame", "blade", "derivative_order", "kind"};
const std::initializer_list<std::string_view> kDofKeys = {
    "name", "unit", "description", "frame", "blade", "derivative_order", "kind", "first_order"};

Matrix read_matrix(const Node& at) {
  if (at.is_mapping()) {
    if (at.has("file")) {
      at.keys({"file"});
      const fs::path file = at["file"].path();
      try {
        return read_matrix_file(file);
      } catch (const InputError& e) {
        at.fail(std::string("in the referenced matrix file: ") + e.what());
      }
    }
    at.keys({"rows", "cols"});
    if (at.has("rows") || at.has("cols")) {
      // Bounded: an empty 0 x 1e9 matrix would still mean 1e9 default signal names.
      const int r = at["rows"].count(SizeLimit::signals, 0),
                c = at["cols"].count(SizeLimit::signals, 0);
      if (r > 0 && c > 0)
        at.fail(std::to_string(r) + " x " + std::to_string(c),
                "an empty shape (rows or cols 0): a matrix given by its shape only is empty");
      return Matrix(r, c);
    }
    at.fail_expected("a list of rows, {file: NAME} or {rows: R, cols: C}");
  }
  if (!at.exists()) at.fail_expected("a matrix (a list of rows)");
  return at.matrix();
}

Matrix optional_matrix(const Node& mats, const char* key) {
  return mats.has(key) ? read_matrix(mats[key]) : Matrix();
}

Signal read_signal(const Node& at, bool dof) {
  Signal s;
  if (!at.is_mapping()) {  // a bare name: `inputs: [flap, aileron]`
    s.name = at.text();
    return s;
  }
  at.keys(dof ? kDofKeys : kSignalKeys);
  s.name = at["name"].text();
  s.unit = at["unit"].text_or("");
  s.description = at["description"].text_or("");
  if (at.has("frame"))
    s.frame = at["frame"].choice<Frame>({{"fixed", Frame::fixed}, {"rotating", Frame::rotating}});
  s.blade = at["blade"].integer_or(0, 0);
  if (s.frame == Frame::rotating && s.blade < 1)
    at.fail("a rotating-frame signal '" + s.name + "' without a blade",
            "blade: 1..N with frame: rotating");
  s.derivative_order = at["derivative_order"].integer_or(0, 0, 2);
  if (at.has("kind"))
    s.kind = at["kind"].choice<StateKind>({{"none", StateKind::none},
                                           {"displacement", StateKind::displacement},
                                           {"rate", StateKind::rate}});
  return s;
}

SignalList read_signals(const Node& list, bool dof = false) {
  SignalList out;
  if (list.exists() && !list.is_list()) list.fail_expected("a list of signals");
  for (const Node& n : list.items()) out.push_back(read_signal(n, dof));
  return out;
}

OperatingPoint read_op(const Node& at) {
  OperatingPoint op;
  at.keys({"parameters", "info"});
  const Node params = at["parameters"];
  if (params.is_mapping()) {  // short form: {V: 100, rho: 1.2}
    for (const auto& [k, v] : params.entries()) op.set(k, v.number());
  } else {
    if (params.exists() && !params.is_list()) params.fail_expected("a list of {name, value, unit}");
    for (const Node& p : params.items()) {
      p.keys({"name", "value", "unit"});
      op.set(p["name"].text(), p["value"].number(), p["unit"].text_or(""));
    }
  }
  const Node info = at["info"];
  if (info.is_mapping()) {
    for (const auto& [k, v] : info.entries()) op.set_info(k, v.text());
  } else {
    if (info.exists() && !info.is_list()) info.fail_expected("a list of {key, value}");
    for (const Node& e : info.items()) {
      e.keys({"key", "value"});
      op.set_info(e["key"].text(), e["value"].text());
    }
  }
  return op;
}

/// Runs a model constructor; its errors (dimensions, NaN, duplicate names) get the file and
/// location of `at`. Errors that already name the file pass through.
template <typename F>
auto with_location(const Node& at, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error& e) {
    if (std::string_view(e.what()).starts_with(at.file().string())) throw;
    at.fail(e.what());
  }
}

StateSpace read_state_space_body(const Node& top, const Node& mats, const OperatingPoint& op) {
  mats.keys({"A", "B", "G", "C", "D", "H"});
  return with_location(mats, [&] {
    return StateSpace(read_matrix(mats["A"]), optional_matrix(mats, "B"),
                      optional_matrix(mats, "G"), optional_matrix(mats, "C"),
                      optional_matrix(mats, "D"), optional_matrix(mats, "H"),
                      read_signals(top["states"]), read_signals(top["inputs"]),
                      read_signals(top["disturbances"]), read_signals(top["outputs"]), op);
  });
}

}  // namespace

AnyModel read_model_document(const Node& top) {
  if (!top.is_mapping()) top.fail_expected("a mapping with 'kind' and 'matrices'");
  if (top.has("asekit")) {
    const int v = top["asekit"].integer(1);
    if (v > model_schema_version)
      top["asekit"].fail("schema version " + std::to_string(v),
                         "at most " + std::to_string(model_schema_version) +
                             " (this asekit is older than the file)");
  }
  enum class Kind { state_space, second_order, periodic };
  if (const Node k = top["kind"]; k.is_scalar()) {
    const std::string t = k.text();
    const auto& known = file_kinds();
    if (t != "state_space" && t != "second_order" && t != "periodic" &&
        std::find(known.begin(), known.end(), t) != known.end())
      k.fail("'" + t + "'",
             "state_space, second_order or periodic: a linear model (ase-linearize "
             "makes one of an aeroelastic or rotor model file)");
  }
  const Kind kind = top.has("kind")
                        ? top["kind"].choice<Kind>({{"state_space", Kind::state_space},
                                                    {"second_order", Kind::second_order},
                                                    {"periodic", Kind::periodic}})
                        : Kind::state_space;
  switch (kind) {
    case Kind::state_space:
      top.keys({"asekit", "kind", "operating_point", "states", "inputs", "disturbances", "outputs",
                "matrices"});
      return read_state_space_body(top, top["matrices"], read_op(top["operating_point"]));
    case Kind::second_order: {
      top.keys({"asekit", "kind", "operating_point", "dofs", "inputs", "disturbances", "outputs",
                "matrices"});
      const OperatingPoint op = read_op(top["operating_point"]);
      const Node mats = top["matrices"];
      mats.keys({"M", "Cd", "K", "F", "Fw", "Cq", "Cv", "Ca", "Du", "Dw"});
      SecondOrderModel m;
      m.M = read_matrix(mats["M"]);
      m.Cd = optional_matrix(mats, "Cd");
      m.K = optional_matrix(mats, "K");
      m.F = optional_matrix(mats, "F");
      m.Fw = optional_matrix(mats, "Fw");
      m.Cq = optional_matrix(mats, "Cq");
      m.Cv = optional_matrix(mats, "Cv");
      m.Ca = optional_matrix(mats, "Ca");
      m.Du = optional_matrix(mats, "Du");
      m.Dw = optional_matrix(mats, "Dw");
      m.dofs = read_signals(top["dofs"], true);
      for (const Node& d : top["dofs"].items())
        m.first_order.push_back(d.is_mapping() && d["first_order"].boolean_or(false));
      m.inputs = read_signals(top["inputs"]);
      m.disturbances = read_signals(top["disturbances"]);
      m.outputs = read_signals(top["outputs"]);
      m.op = op;
      with_location(mats, [&] {
        m.normalize();
        return 0;
      });
      return m;
    }
    case Kind::periodic:
      break;
  }
  top.keys({"asekit", "kind", "operating_point", "states", "inputs", "disturbances", "outputs",
            "rotor_speed", "samples"});
  const OperatingPoint op = read_op(top["operating_point"]);
  const Node samples = top["samples"];
  if (!samples.is_list()) samples.fail_expected("a list of {azimuth, matrices}");
  std::vector<StateSpace> ss;
  std::vector<double> az;
  for (const Node& s : samples.items()) {
    s.keys({"azimuth", "matrices", "operating_point"});
    az.push_back(s["azimuth"].number());
    ss.push_back(read_state_space_body(
        top, s["matrices"], s.has("operating_point") ? read_op(s["operating_point"]) : op));
  }
  const double omega = top["rotor_speed"].number();
  return with_location(top,
                       [&] { return PeriodicStateSpace(std::move(ss), std::move(az), omega); });
}

}  // namespace ase
