#include "asekit/control/tuning_spec.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <ostream>

#include "asekit/core/error.hpp"
#include "asekit/core/frequency_damping.hpp"
#include "asekit/core/interconnect.hpp"
#include "asekit/io/atomic_file.hpp"
#include "asekit/io/mat_matrices.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string t;
  for (const auto& n : v) t += (t.empty() ? "" : ", ") + n;
  return t;
}

// A non-empty list of names.
std::vector<std::string> names(const Node& n) {
  if (!n.is_list() || n.size() == 0) n.fail_expected("a non-empty list of signal names");
  return n.texts();
}

// A number (every entry) or rows x cols numbers.
Eigen::MatrixXd matrix(const Node& n, Eigen::Index rows, Eigen::Index cols) {
  if (n.is_scalar()) return Eigen::MatrixXd::Constant(rows, cols, n.number());
  return n.matrix(rows, cols);
}

// name: value entries of a mapping in name order (the row order of earlier versions).
std::vector<NamedValue> named_values(const Node& n, const char* expected) {
  if (n.exists() && !n.is_mapping()) n.fail_expected(expected);
  std::vector<NamedValue> out;
  for (const auto& [key, v] : n.entries()) out.push_back({key, v.number(), v.ref()});
  std::sort(out.begin(), out.end(),
            [](const NamedValue& a, const NamedValue& b) { return a.name < b.name; });
  return out;
}

void check_keys(const Node& top) {
  if (!top.is_mapping()) top.fail_expected("a mapping with plants, measured, inputs, ...");
  top.keys({"asekit", "kind", "plants", "actuator", "measured", "inputs", "gust", "performance",
            "effort", "disturbance_intensity", "gain", "elements", "aggregate", "constraints",
            "solver", "history", "parameters_mat", "controller", "closed_loop"});
  top["gust"].keys({"input", "spectrum", "sigma", "scale_length", "order", "rolloff"});
  top["gain"].keys({"start", "free", "lower", "upper"});
  top["constraints"].keys({"damping", "rms", "gain_margin"});
  top["constraints"]["damping"].keys({"zeta_min", "alpha", "omega_min", "omega_max", "rho"});
  top["solver"].keys({"method", "tolerance", "max_iterations", "starts"});
  if (top["plants"].is_list())
    for (const Node& p : top["plants"].items())
      p.keys({"name", "file", "model", "operating_points", "velocity", "weight"});
  if (top["elements"].is_list())
    for (const Node& e : top["elements"].items())
      e.keys({"name", "kind", "from", "to", "parameters", "lower", "upper", "fixed", "A", "B", "C",
              "D"});
}

ControllerElement read_element(const Node& e, const std::vector<std::string>& measured,
                               const std::vector<std::string>& inputs) {
  auto signals = [&](const char* key, const std::vector<std::string>& list, const char* what) {
    const Node v = e[key];
    if (!v.exists()) e.fail(std::string("expected '") + key + "'");
    std::vector<int> out;
    for (const auto& n : v.is_scalar() ? std::vector<std::string>{v.text()} : names(v)) {
      const auto it = std::find(list.begin(), list.end(), n);
      if (it == list.end())
        v.fail("'" + n + "' is not one of the " + what + " (" + join(list) + ")");
      out.push_back(static_cast<int>(it - list.begin()));
    }
    return out;
  };
  const std::string name = e["name"].text_or(e.pointer());
  const Node kj = e["kind"];
  if (!kj.exists())
    e.fail("expected 'kind: gain | lead_lag | washout | notch | second_order | state_space'");
  ElementKind kind{};
  try {
    kind = element_kind_from_string(kj.text());
  } catch (const InputError& x) {
    kj.fail(x.what());
  }
  const auto in = signals("from", measured, "measured outputs");
  const auto out = signals("to", inputs, "tuned inputs");
  if (kind == ElementKind::state_space) {
    const Eigen::Index n = e["A"].is_list() ? static_cast<Eigen::Index>(e["A"].size()) : 0;
    const auto m = static_cast<Eigen::Index>(in.size()), l = static_cast<Eigen::Index>(out.size());
    auto mat = [&](const char* key, Eigen::Index r, Eigen::Index c) {
      return e[key].exists() ? matrix(e[key], r, c) : Eigen::MatrixXd::Zero(r, c).eval();
    };
    ControllerElement el = ControllerElement::state_space(
        name, in, out, mat("A", n, n), mat("B", n, m), mat("C", l, n), mat("D", l, m));
    if (e["fixed"].exists()) {
      // fixed: [A, C] holds whole matrices at their start values.
      const Eigen::Index sizes[] = {n * n, n * m, l * n, l * m};
      const char* keys[] = {"A", "B", "C", "D"};
      for (const auto& f : names(e["fixed"])) {
        Eigen::Index o = 0;
        bool found = false;
        for (int k = 0; k < 4; o += sizes[k], ++k)
          if (f == keys[k]) {
            found = true;
            for (Eigen::Index j = 0; j < sizes[k]; ++j)
              el.free[static_cast<std::size_t>(o + j)] = false;
          }
        if (!found) e["fixed"].fail("found '" + f + "', expected A, B, C or D");
      }
    }
    return el;
  }
  if (in.size() != 1 || out.size() != 1)
    e.fail(std::string(to_string(kind)) +
           " is single-input single-output: give one 'from' and one 'to'");
  const auto pnames = element_parameter_names(kind);
  const Node pj = e["parameters"];
  if (!pj.is_mapping())
    pj.fail_expected("a mapping of " + std::to_string(pnames.size()) + " parameters");
  auto index = [&](const Node& at, const std::string& key, const char* what) {
    const auto k = std::find(pnames.begin(), pnames.end(), key);
    if (k == pnames.end()) at.fail("'" + key + "' is " + what + " of " + to_string(kind));
    return static_cast<Eigen::Index>(k - pnames.begin());
  };
  for (const auto& key : pj.key_names()) index(pj[key], key, "not a parameter");
  Eigen::VectorXd t(static_cast<Eigen::Index>(pnames.size()));
  for (std::size_t j = 0; j < pnames.size(); ++j) {
    if (!pj.has(pnames[j])) pj.fail("missing '" + pnames[j] + "'");
    t(static_cast<Eigen::Index>(j)) = pj[pnames[j]].number();
  }
  ControllerElement el = ControllerElement::siso(name, kind, in[0], out[0], t);
  for (const auto& [key, v] : e["lower"].entries())
    el.lower(index(v, key, "not a parameter")) = v.number();
  for (const auto& [key, v] : e["upper"].entries())
    el.upper(index(v, key, "not a parameter")) = v.number();
  if (e["fixed"].exists())
    for (const auto& f : names(e["fixed"]))
      el.free[static_cast<std::size_t>(index(e["fixed"], f, "not a parameter"))] = false;
  return el;
}

int index_of(const SignalList& list, const std::string& name, const std::string& what,
             const std::string& plant) {
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i].name == name) return static_cast<int>(i);
  std::vector<std::string> known;
  for (const auto& s : list) known.push_back(s.name);
  throw SignalError(plant + ": no " + what + " named '" + name + "' (has: " + join(known) + ")");
}

// A disturbance feed-through makes an output's white-noise RMS infinite. Entries at rounding
// level of the output row (left by series connections) do not count.
bool has_noise_feedthrough(const StateSpace& ss, int r) {
  if (ss.num_disturbances() == 0) return false;
  const double scale = std::max(1.0, ss.C().row(r).cwiseAbs().maxCoeff());
  return ss.H().row(r).cwiseAbs().maxCoeff() > 1e-12 * scale;
}

struct Source {
  const TuningPlantSpec* spec;
  std::string name;
  StateSpace ss;
};

std::vector<Source> load_plants(const TuningSpec& spec, const ModelOpener& open_model) {
  std::vector<Source> sources;
  for (const auto& p : spec.plants) {
    if (!p.file.empty()) {
      sources.push_back(
          {&p, p.name.empty() ? p.file.stem().string() : p.name, read_state_space(p.file)});
      continue;
    }
    if (!open_model) p.ref.fail("model plants need a model opener (kinds/model_kinds.hpp)");
    std::shared_ptr<const RelinearizableModel> model;
    try {
      const auto& first = p.operating_points.front();
      model = open_model(p.model, first.empty() ? std::string("V") : first.front().name);
    } catch (const InputError& x) {
      p.ref.fail(x.what());
    }
    for (const auto& point : p.operating_points) {
      OperatingPoint op = model->nominal();
      std::string label;
      std::vector<std::string> seen;
      for (const auto& v : point) {
        const std::string name = model->parameter_name(v.name);  // aliases: velocity = V
        if (name.empty())
          v.ref.fail("not a parameter of the model (has: " + join(model->parameters()) + ")");
        if (std::find(seen.begin(), seen.end(), name) != seen.end())
          v.ref.fail("'" + name + "' is given twice; give it once");
        seen.push_back(name);
        op.set(name, v.value);
        label += (label.empty() ? "" : ",") + v.name + "=" + format_double(v.value);
      }
      sources.push_back({&p, (p.name.empty() ? "" : p.name + "@") + label, model->linearize(op)});
    }
  }
  return sources;
}

}  // namespace

TuningSpec read_tuning_spec(const std::filesystem::path& path) {
  return read_tuning_spec(Document::load(path));
}

TuningSpec read_tuning_spec(const Document& doc) {
  const std::filesystem::path& path = doc.path();
  doc.require_kind("tuning", "a tuning file for ase-tune");
  const Node top = doc.root();
  check_keys(top);
  TuningSpec s;
  s.file = path;
  s.root = top.ref();
  const Node plants = top["plants"];
  if (!plants.is_list() || plants.size() == 0) plants.fail_expected("a list of plants");
  for (const Node& pj : plants.items()) {
    TuningPlantSpec p;
    p.ref = pj.ref();
    p.name = pj["name"].text_or("");
    if (pj["velocity"].exists()) p.velocity = pj["velocity"].number();
    p.weight = pj["weight"].number_or(1.0);
    if (pj["file"].exists()) {
      p.file = pj["file"].path();
    } else {
      const Node ops = pj["operating_points"];
      if (!pj["model"].exists() || !ops.exists())
        pj.fail(
            "expected 'file: STATE_SPACE_FILE' or 'model: MODEL_FILE' with "
            "'operating_points: [{V: 120}, ...]'");
      if (!ops.is_list() || ops.size() == 0)
        ops.fail_expected("a non-empty list of mappings parameter: value");
      p.model = pj["model"].path();
      for (const Node& oj : ops.items()) {
        if (!oj.is_mapping() || oj.key_names().empty())
          oj.fail_expected("a mapping parameter: value");
        p.operating_points.push_back(named_values(oj, "a mapping parameter: value"));
      }
    }
    s.plants.push_back(std::move(p));
  }
  s.measured = names(top["measured"]);
  s.inputs = names(top["inputs"]);
  s.performance = named_values(top["performance"], "a mapping output: weight");
  s.effort = named_values(top["effort"], "a mapping input: weight");
  s.disturbance_intensity = top["disturbance_intensity"].number_or(1.0);
  if (top["actuator"].exists()) s.actuator = top["actuator"].path();
  if (const Node g = top["gust"]; g.exists()) {
    if (!g.is_mapping()) g.fail_expected("a mapping (input, spectrum, sigma, ...)");
    GustShaping gs;
    gs.input = g["input"].text_or(gs.input);
    if (g["spectrum"].exists()) {
      try {
        gs.turbulence.kind = spectrum_from_string(g["spectrum"].text());
      } catch (const InputError& x) {
        g["spectrum"].fail(x.what());
      }
    }
    gs.turbulence.sigma = g["sigma"].number_or(gs.turbulence.sigma);
    gs.turbulence.scale_length = g["scale_length"].number_or(gs.turbulence.scale_length);
    gs.order = g["order"].integer_or(gs.order, 1, 12);
    gs.rolloff = g["rolloff"].number_or(gs.rolloff);
    s.gust = gs;
  }
  const Node constraints = top["constraints"];
  s.rms_limits = named_values(constraints["rms"], "a mapping signal: RMS limit");
  for (const auto& r : s.rms_limits)
    if (!(r.value > 0)) r.ref.fail("expected an RMS limit > 0");
  if (const Node gm = constraints["gain_margin"]; gm.exists()) {
    s.gain_margin = gm.number();
    if (!(*s.gain_margin > 1)) gm.fail("expected a factor > 1 (2 = 6 dB)");
  }
  if (const Node d = constraints["damping"]; d.exists()) {
    DampingRequirement q;
    q.use_zeta = d["zeta_min"].exists();
    q.zeta_min = d["zeta_min"].number_or(-2);
    q.use_alpha = d["alpha"].exists();
    q.alpha = d["alpha"].number_or(q.alpha);
    q.omega_min = d["omega_min"].number_or(q.omega_min);
    q.omega_max = d["omega_max"].number_or(q.omega_max);
    q.rho = d["rho"].number_or(q.rho);
    s.damping = q;
  }
  const auto nu = static_cast<Eigen::Index>(s.inputs.size()),
             ny = static_cast<Eigen::Index>(s.measured.size());
  const Node gain = top["gain"];
  if (const Node st = gain["start"]; st.exists()) {
    s.gain.start_ref = st.ref();
    if (st.is_scalar() && st.text() == "lqr")
      s.gain.lqr_start = true;
    else
      s.gain.start = matrix(st, nu, ny);
  }
  if (gain["free"].exists()) s.gain.free = matrix(gain["free"], nu, ny);
  if (gain["lower"].exists()) s.gain.lower = matrix(gain["lower"], nu, ny);
  if (gain["upper"].exists()) s.gain.upper = matrix(gain["upper"], nu, ny);
  if (const Node el = top["elements"]; el.exists()) {
    if (!el.is_list()) el.fail_expected("a list of controller elements");
    for (const Node& e : el.items()) s.elements.push_back(read_element(e, s.measured, s.inputs));
  }
  if (top["aggregate"].exists())
    s.aggregate = top["aggregate"].choice<Aggregate>(
        {{"sum", Aggregate::sum}, {"max", Aggregate::smooth_max}});
  const Node solver = top["solver"];
  if (solver["method"].exists())
    s.solver.kind = solver["method"].choice<SolverKind>({{"ipopt", SolverKind::ipopt},
                                                         {"cobyla", SolverKind::cobyla},
                                                         {"bobyqa", SolverKind::bobyqa},
                                                         {"multistart", SolverKind::multistart}});
  s.solver.tolerance = solver["tolerance"].number_or(s.solver.tolerance);
  s.solver.max_iterations = solver["max_iterations"].integer_or(s.solver.max_iterations, 1);
  s.solver.starts = solver["starts"].integer_or(s.solver.starts, 1, 100000);
  auto file = [&](const char* key) {
    return top[key].exists() ? top[key].path() : std::filesystem::path();
  };
  s.history = file("history");
  s.parameters_mat = file("parameters_mat");
  s.controller = file("controller");
  s.closed_loop = file("closed_loop");
  return s;
}

TuningStudy build_tuning_study(const TuningSpec& spec, const ModelOpener& open_model) {
  TuningStudy s;
  s.solver = spec.solver;
  s.measured = spec.measured;
  s.inputs = spec.inputs;
  s.history = spec.history;
  s.parameters_mat = spec.parameters_mat;
  s.controller = spec.controller;
  s.closed_loop = spec.closed_loop;
  std::optional<StateSpace> actuator;
  if (spec.actuator) actuator = read_state_space(*spec.actuator);
  const auto sources = load_plants(spec, open_model);
  for (std::size_t k = 0; k < sources.size(); ++k) {
    StateSpace ss = sources[k].ss;
    if (actuator) ss = series(*actuator, ss);
    if (spec.gust) {
      auto gs = *spec.gust;
      if (sources[k].spec->velocity) gs.turbulence.velocity = *sources[k].spec->velocity;
      ss = shape_gust(ss, gs);
    }
    s.models.push_back(ss);
    H2Plant h;
    h.name = sources[k].name;
    h.A = ss.A();
    h.B.resize(ss.num_states(), static_cast<Eigen::Index>(s.inputs.size()));
    std::vector<int> iu;
    for (std::size_t j = 0; j < s.inputs.size(); ++j) {
      iu.push_back(index_of(ss.inputs(), s.inputs[j], "input", h.name));
      h.B.col(static_cast<Eigen::Index>(j)) = ss.B().col(iu.back());
    }
    h.C.resize(static_cast<Eigen::Index>(s.measured.size()), ss.num_states());
    for (std::size_t j = 0; j < s.measured.size(); ++j) {
      const int r = index_of(ss.outputs(), s.measured[j], "output", h.name);
      h.C.row(static_cast<Eigen::Index>(j)) = ss.C().row(r);
      for (int u : iu)
        if (ss.D()(r, u) != 0)
          throw InputError(h.name + ": measured output '" + s.measured[j] +
                           "' has a direct feedthrough from a tuned input (D != 0): the static "
                           "loop would be algebraic; measure a signal without feedthrough");
    }
    h.G = ss.G();
    h.W = Eigen::MatrixXd::Identity(ss.num_disturbances(), ss.num_disturbances()) *
          spec.disturbance_intensity;
    const auto nz = static_cast<Eigen::Index>(spec.performance.size() + spec.effort.size());
    if (nz == 0) spec.root.fail("no performance outputs and no effort weights");
    h.Cz = Eigen::MatrixXd::Zero(nz, ss.num_states());
    h.Dz = Eigen::MatrixXd::Zero(nz, h.B.cols());
    h.Wz = Eigen::MatrixXd::Zero(nz, nz);
    Eigen::Index z = 0;
    for (const auto& w : spec.performance) {
      const int r = index_of(ss.outputs(), w.name, "output", h.name);
      if (has_noise_feedthrough(ss, r))
        throw InputError(
            h.name + ": performance output '" + w.name +
            "' has a disturbance feedthrough (H != 0): its white-noise RMS is infinite");
      h.Cz.row(z) = ss.C().row(r);
      for (std::size_t j = 0; j < iu.size(); ++j)
        h.Dz(z, static_cast<Eigen::Index>(j)) = ss.D()(r, iu[j]);
      h.Wz(z, z) = w.value;
      if (k == 0) s.z_names.push_back(w.name);
      ++z;
    }
    for (const auto& w : spec.effort) {
      const auto it = std::find(s.inputs.begin(), s.inputs.end(), w.name);
      if (it == s.inputs.end()) w.ref.fail("not one of the tuned inputs");
      h.Dz(z, it - s.inputs.begin()) = 1;
      h.Wz(z, z) = w.value;
      if (k == 0) s.z_names.push_back(w.name);
      ++z;
    }
    // RMS limits: a plant output (no disturbance feed-through) or a tuned input.
    const auto nr = static_cast<Eigen::Index>(spec.rms_limits.size());
    h.Cr = Eigen::MatrixXd::Zero(nr, ss.num_states());
    h.Dr = Eigen::MatrixXd::Zero(nr, h.B.cols());
    h.rms_limits.resize(nr);
    Eigen::Index q = 0;
    for (const auto& lim : spec.rms_limits) {
      h.rms_limits(q) = lim.value;
      h.rms_names.push_back(lim.name);
      const auto tuned = std::find(s.inputs.begin(), s.inputs.end(), lim.name);
      if (tuned != s.inputs.end()) {
        h.Dr(q++, tuned - s.inputs.begin()) = 1;
        continue;
      }
      const int r = index_of(ss.outputs(), lim.name, "output or tuned input", h.name);
      if (has_noise_feedthrough(ss, r))
        lim.ref.fail("output '" + lim.name + "' of plant " + h.name +
                     " has a disturbance feed-through: its RMS is infinite");
      h.Cr.row(q) = ss.C().row(r);
      for (std::size_t j = 0; j < iu.size(); ++j)
        h.Dr(q, static_cast<Eigen::Index>(j)) = ss.D()(r, iu[j]);
      ++q;
    }
    if (h.G.cols() == 0)
      throw InputError(h.name + ": plant has no disturbance inputs for the H2 cost");
    s.problem.plants.push_back(h);
    s.problem.weights.push_back(sources[k].spec->weight);
  }
  // Gain margin at the loop break points: for every plant and tuned input, copies with that
  // input's loop gain multiplied by g and 1/g (weight 0: they add no cost, only the requirement
  // that the closed loop is stable there, plus the damping constraint when one is given).
  if (spec.gain_margin) {
    const double g = *spec.gain_margin;
    const std::size_t n0 = s.problem.plants.size();
    for (std::size_t i = 0; i < n0; ++i)
      for (std::size_t j = 0; j < s.inputs.size(); ++j)
        for (const double f : {g, 1 / g}) {
          H2Plant q = s.problem.plants[i];
          const auto c = static_cast<Eigen::Index>(j);
          q.name += " (loop gain x" + format_double(f) + " at " + s.inputs[j] + ")";
          q.B.col(c) *= f;
          q.Dz.col(c) *= f;
          q.Cr.resize(0, q.A.rows());
          q.Dr.resize(0, q.B.cols());
          q.rms_limits.resize(0);
          q.rms_names.clear();
          s.problem.plants.push_back(q);
          s.problem.weights.push_back(0.0);
        }
  }
  const auto nu = static_cast<Eigen::Index>(s.inputs.size()),
             ny = static_cast<Eigen::Index>(s.measured.size());
  Eigen::MatrixXd K0 = spec.gain.start.value_or(Eigen::MatrixXd::Zero(nu, ny));
  if (spec.gain.lqr_start) {
    const auto& p = s.problem.plants.front();
    if (ny != p.A.rows() || std::abs(p.C.determinant()) < 1e-12)
      spec.gain.start_ref.fail("'lqr' needs the measured outputs to determine the full state");
    const Eigen::MatrixXd Q = p.Cz.transpose() * p.Wz * p.Cz, R = p.Dz.transpose() * p.Wz * p.Dz;
    K0 = lqr_gain(p.A, p.B, Q, R) * p.C.inverse();
  }
  s.problem.gain = StructuredGain::full(K0);
  if (spec.gain.free) s.problem.gain.free = spec.gain.free->array() != 0.0;
  if (spec.gain.lower) s.problem.gain.lower = *spec.gain.lower;
  if (spec.gain.upper) s.problem.gain.upper = *spec.gain.upper;
  s.problem.elements = spec.elements;
  s.problem.aggregate = spec.aggregate;
  s.problem.damping = spec.damping;
  s.problem.check();
  return s;
}

namespace {

const char* limit_state(double g) { return g > 1e-6 ? "violated" : g > -1e-2 ? "active" : ""; }

void report_rows(const TuningStudy& s, const Eigen::VectorXd& p, const std::string& stage,
                 ResultTable& plants, ResultTable& signals, ResultTable& poles) {
  const auto ctrl = s.problem.controller();
  const Eigen::MatrixXd K = ctrl.augmented_gain(p);
  for (const auto& plant : s.problem.plants) {
    const auto a = ctrl.augment(plant);
    const auto h = evaluate_h2(a, K, false);
    TableCell zeta, ks, state;
    if (s.problem.damping && h.stable) {
      const auto d = evaluate_damping(a, K, *s.problem.damping);
      zeta = d.min_zeta;
      ks = d.ks;
      state = std::string(limit_state(d.ks));
    }
    plants.add_row({stage, plant.name, h.stable ? TableCell(h.J) : TableCell(), h.stable,
                    h.max_real, zeta, ks, state});
    const Eigen::VectorXcd ev = (a.A + a.B * K * a.C).eigenvalues();
    for (Eigen::Index i = 0; i < ev.size(); ++i) {
      poles.add_row({stage, plant.name, ev(i).real(), ev(i).imag(), natural_frequency_hz(ev(i)),
                     ev(i) != 0.0 ? TableCell(damping_ratio(ev(i))) : TableCell()});
    }
    if (!h.stable) continue;
    // RMS of every weighted signal: diag(C_cl P C_cl^T), C_cl = Cz + Dz K C.
    const Eigen::MatrixXd Ccl = a.Cz + a.Dz * K * a.C;
    for (std::size_t i = 0; i < s.z_names.size(); ++i) {
      const auto row = static_cast<Eigen::Index>(i);
      const double var = (Ccl.row(row) * h.P * Ccl.row(row).transpose())(0, 0);
      signals.add_row({stage, plant.name, s.z_names[i], std::sqrt(std::max(var, 0.0)), TableCell(),
                       std::string()});
    }
    const auto r = evaluate_rms_limits(a, K, h.P, false);
    for (Eigen::Index i = 0; i < r.rms.size(); ++i)
      signals.add_row({stage, plant.name, plant.rms_names[static_cast<std::size_t>(i)], r.rms(i),
                       plant.rms_limits(i), std::string(limit_state(r.g(i)))});
  }
}

// Visits K (element "") and every element's parameters: (element, kind, parameter, value,
// is a matrix, first of its element).
template <typename F>
void visit_parameters(const TuningStudy& s, const Eigen::VectorXd& p, F&& f) {
  auto ctrl = s.problem.controller();
  ctrl.assign(p);
  f(std::string(), std::string(), std::string("K"), ctrl.gain.value, true, true);
  for (const auto& e : ctrl.elements) {
    const std::string kind = to_string(e.kind);
    if (e.kind == ElementKind::state_space) {
      const auto r = e.realize(e.theta);
      f(e.name, kind, std::string("A"), r.A, true, true);
      f(e.name, kind, std::string("B"), r.B, true, false);
      f(e.name, kind, std::string("C"), r.C, true, false);
      f(e.name, kind, std::string("D"), r.D, true, false);
    } else {
      const auto names = element_parameter_names(e.kind);
      for (std::size_t j = 0; j < names.size(); ++j)
        f(e.name, kind, names[j],
          Eigen::MatrixXd::Constant(1, 1, e.theta(static_cast<Eigen::Index>(j))), false, j == 0);
    }
  }
}

void write_matrix(std::ostream& out, const Eigen::MatrixXd& K) {
  out << "[";
  for (Eigen::Index i = 0; i < K.rows(); ++i) {
    out << (i ? ", [" : "[");
    for (Eigen::Index j = 0; j < K.cols(); ++j) out << (j ? ", " : "") << format_double(K(i, j));
    out << "]";
  }
  out << "]";
}

Eigen::MatrixXd diagonal(const std::vector<double>& v, Eigen::Index n, const char* what) {
  if (static_cast<Eigen::Index>(v.size()) != n)
    throw InputError(std::string(what) + ": " + std::to_string(v.size()) + " weights, expected " +
                     std::to_string(n));
  return Eigen::Map<const Eigen::VectorXd>(v.data(), n).asDiagonal().toDenseMatrix();
}

}  // namespace

ResultDocument tuning_report(const TuningStudy& s, const TuningResult* r) {
  ResultDocument doc;
  doc.tool = "ase-tune";
  ResultTable plants("plants", {{"stage", ""},
                                {"plant", ""},
                                {"cost", ""},
                                {"stable", ""},
                                {"max_real", "1/s"},
                                {"min_damping", ""},
                                {"damping_constraint", ""},
                                {"damping_state", ""}});
  ResultTable signals(
      "signals",
      {{"stage", ""}, {"plant", ""}, {"signal", ""}, {"rms", ""}, {"limit", ""}, {"state", ""}});
  ResultTable poles("poles", {{"stage", ""},
                              {"plant", ""},
                              {"real", "1/s"},
                              {"imag", "rad/s"},
                              {"freq_hz", "Hz"},
                              {"damping", ""}});
  report_rows(s, s.problem.parameters(), "before", plants, signals, poles);
  if (r) report_rows(s, r->parameters, "after", plants, signals, poles);
  doc.tables = {plants, signals, poles};
  if (!r) return doc;
  ResultTable params("parameters", {{"element", ""},
                                    {"kind", ""},
                                    {"parameter", ""},
                                    {"row", ""},
                                    {"column", ""},
                                    {"value", ""}});
  visit_parameters(
      s, r->parameters,
      [&](const std::string& el, const std::string& kind, const std::string& name,
          const Eigen::MatrixXd& M, bool matrix, bool) {
        for (Eigen::Index i = 0; i < M.rows(); ++i)
          for (Eigen::Index j = 0; j < M.cols(); ++j)
            params.add_row({el.empty() ? std::string("K") : el,
                            kind.empty() ? std::string("gain") : kind, name,
                            matrix ? TableCell(static_cast<long long>(i)) : TableCell(),
                            matrix ? TableCell(static_cast<long long>(j)) : TableCell(), M(i, j)});
      });
  ResultTable cons("constraints", {{"constraint", ""}, {"value", ""}, {"state", ""}});
  const auto cnames = s.problem.constraint_names();
  for (Eigen::Index i = 0; i < r->constraints.size(); ++i)
    cons.add_row({cnames[static_cast<std::size_t>(i)], r->constraints(i),
                  std::string(limit_state(r->constraints(i)))});
  doc.tables.push_back(params);
  doc.tables.push_back(cons);
  doc.metadata = {{"status", r->status},
                  {"success", r->success ? "true" : "false"},
                  {"objective", format_double(r->objective)},
                  {"evaluations", std::to_string(r->evaluations)},
                  {"gradient_evaluations", std::to_string(r->gradient_evaluations)}};
  if (!r->start_violations.empty()) {
    std::string v;
    for (const auto& t : r->start_violations) v += (v.empty() ? "" : "; ") + t;
    doc.metadata.emplace_back("infeasible_at_start", v);
  }
  doc.metadata.emplace_back("infeasible", r->infeasible ? "true" : "false");
  if (!r->violated_constraint.empty()) {
    doc.metadata.emplace_back("violated_constraint", r->violated_constraint);
    doc.metadata.emplace_back("violation", format_double(r->violation));
  }
  return doc;
}

std::string yaml_quote(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          static const char* hex = "0123456789abcdef";
          out += "\\x";
          out += hex[(c >> 4) & 0xf];
          out += hex[c & 0xf];
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

void write_tuned_parameters(std::ostream& out, const TuningStudy& s, const TuningResult& r) {
  out << "parameters:\n";
  bool open = false;
  visit_parameters(s, r.parameters,
                   [&](const std::string& el, const std::string& kind, const std::string& name,
                       const Eigen::MatrixXd& M, bool matrix, bool first) {
                     if (el.empty()) {
                       out << "  K: ";
                       write_matrix(out, M);
                       out << "\n";
                       return;
                     }
                     if (first) {
                       if (open) out << "}\n";
                       out << "  " << yaml_quote(el) << ": {kind: " << kind;
                       open = true;
                     }
                     out << ", " << name << ": ";
                     if (matrix)
                       write_matrix(out, M);
                     else
                       out << format_double(M(0, 0));
                   });
  if (open) out << "}\n";
  out << "objective: " << format_double(r.objective) << "\nconstraints:\n";
  const auto cnames = s.problem.constraint_names();
  for (Eigen::Index i = 0; i < r.constraints.size(); ++i)
    out << "  " << yaml_quote(cnames[static_cast<std::size_t>(i)]) << ": "
        << format_double(r.constraints(i)) << "\n";
  if (r.constraints.size() == 0) out << "  {}\n";
  out << "status: {success: " << (r.success ? "true" : "false")
      << ", message: " << yaml_quote(r.status) << ", evaluations: " << r.evaluations << "}\n";
}

void write_tuning_files(const TuningStudy& s, const TuningResult& r) {
  if (!s.history.empty())
    write_text_atomically(s.history, [&](std::ostream& h) {
      h << "iteration,evaluations,objective,max_constraint\n";
      for (const auto& row : r.history)
        h << row.iteration << "," << row.evaluations << "," << format_double(row.objective) << ","
          << format_double(row.max_constraint) << "\n";
    });
  if (!s.parameters_mat.empty()) {
    // K, ELEMENT_PARAM scalars (state-space elements: ELEMENT_A, ...), objective, success.
    std::vector<std::pair<std::string, Matrix>> v;
    visit_parameters(s, r.parameters,
                     [&](const std::string& el, const std::string&, const std::string& name,
                         const Eigen::MatrixXd& M, bool,
                         bool) { v.emplace_back(el.empty() ? name : el + "_" + name, M); });
    v.emplace_back("objective", Matrix::Constant(1, 1, r.objective));
    v.emplace_back("success", Matrix::Constant(1, 1, r.success ? 1.0 : 0.0));
    write_mat_matrices(s.parameters_mat, v);
  }
  if (!r.success) return;
  const StateSpace c =
      controller_state_space(s.problem.controller(), r.parameters, s.measured, s.inputs);
  if (!s.controller.empty()) write_model(AnyModel(c), s.controller);
  if (s.closed_loop.empty()) return;
  // Closed-loop plants (plant + controller, core/interconnect dynamic_feedback), one file per
  // plant, {plant} replaced by the plant's name; any format ase-export reads.
  const std::string tmpl = s.closed_loop.string();
  const auto at = tmpl.find("{plant}");
  if (at == std::string::npos && s.models.size() > 1)
    throw InputError("closed_loop: '" + tmpl + "' needs {plant} for several plants");
  for (std::size_t i = 0; i < s.models.size(); ++i) {
    const std::string& name = s.problem.plants[i].name;
    for (std::size_t j = 0; j < i; ++j)
      if (s.problem.plants[j].name == name)
        throw InputError("closed_loop: two plants are called '" + name +
                         "'; give them different names");
    std::string f = tmpl;
    if (at != std::string::npos) f.replace(at, 7, name);
    write_model(AnyModel(dynamic_feedback(s.models[i], c)), f);
  }
}

Eigen::MatrixXd lqr_design(const StateSpace& ss, const std::vector<double>& q,
                           const std::vector<double>& r) {
  return lqr_gain(ss.A(), ss.B(), diagonal(q, ss.num_states(), "--q"),
                  diagonal(r, ss.num_inputs(), "--r"));
}

void write_lqg_element(std::ostream& out, const StateSpace& ss, const std::string& label,
                       const std::vector<std::string>& ys, const std::vector<std::string>& us,
                       const std::vector<double>& q, const std::vector<double>& rw,
                       const std::vector<double>& qn, const std::vector<double>& rn) {
  if (ys.empty() || us.empty())
    throw InputError("--lqg needs --measured and --inputs (comma-separated names)");
  Eigen::MatrixXd B(ss.num_states(), static_cast<Eigen::Index>(us.size())),
      C(static_cast<Eigen::Index>(ys.size()), ss.num_states());
  for (std::size_t j = 0; j < us.size(); ++j)
    B.col(static_cast<Eigen::Index>(j)) = ss.B().col(index_of(ss.inputs(), us[j], "input", label));
  for (std::size_t j = 0; j < ys.size(); ++j)
    C.row(static_cast<Eigen::Index>(j)) =
        ss.C().row(index_of(ss.outputs(), ys[j], "output", label));
  const Eigen::MatrixXd Qn =
      ss.G() * diagonal(qn, ss.num_disturbances(), "--qn") * ss.G().transpose();
  const auto r = lqg_controller(ss.A(), B, C, diagonal(q, ss.num_states(), "--q"),
                                diagonal(rw, static_cast<Eigen::Index>(us.size()), "--r"), Qn,
                                diagonal(rn, static_cast<Eigen::Index>(ys.size()), "--rn"));
  auto list = [](const std::vector<std::string>& v) {
    std::string t;
    for (const auto& n : v) t += (t.empty() ? "" : ", ") + yaml_quote(n);
    return "[" + t + "]";
  };
  out << "# LQG controller of " << label
      << " (u = +K x_hat): paste as the start of a tuning file's elements\nelements:\n"
      << "  - {name: lqg, kind: state_space, from: " << list(ys) << ", to: " << list(us)
      << ",\n     A: ";
  write_matrix(out, r.A);
  out << ",\n     B: ";
  write_matrix(out, r.B);
  out << ",\n     C: ";
  write_matrix(out, r.C);
  out << ",\n     D: ";
  write_matrix(out, r.D);
  out << "}\nstatus: ok\n";
}

}  // namespace ase
