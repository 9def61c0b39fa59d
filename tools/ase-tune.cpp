// ase-tune: structured static output-feedback gain tuned over several plants (H2 cost under
// white disturbance, control effort, damping constraints) with Ipopt or NLopt; --lqr gives a
// reference LQR design. parse -> control/tuning_*.hpp -> result YAML, history CSV
// (docs/control.md).
#include <cmath>
#include <iostream>
#include <sstream>

#include "control/tuning_solvers.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/model_file.hpp"
#include "io/number_format.hpp"
#include "io/yaml_model.hpp"
#include "support/tool_main.hpp"

namespace {

using namespace ase;
using json = nlohmann::json;

struct Reader {
  const YamlTree& t;
  std::string file;
  [[noreturn]] void fail(const std::string& ptr, const std::string& what) const {
    throw InputError(file + ": " + t.locate(ptr) + ": key '" + ptr + "': " + what);
  }
  const json* get(const json& node, const std::string& key) const {
    return node.is_object() && node.contains(key) ? &node.at(key) : nullptr;
  }
  double number(const json& v, const std::string& ptr) const {
    double d = 0;
    if (!v.is_string() || !parse_double(v.get<std::string>(), d) || !std::isfinite(d))
      fail(ptr, "found '" + v.dump() + "', expected a finite number");
    return d;
  }
  std::string text(const json& v, const std::string& ptr) const {
    if (!v.is_string()) fail(ptr, "found " + v.dump() + ", expected a text value");
    return v.get<std::string>();
  }
  std::vector<std::string> names(const json& v, const std::string& ptr) const {
    if (!v.is_array() || v.empty()) fail(ptr, "expected a non-empty list of signal names");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < v.size(); ++i)
      out.push_back(text(v[i], ptr + "/" + std::to_string(i)));
    return out;
  }
  Eigen::MatrixXd matrix(const json& v, const std::string& ptr, Eigen::Index r,
                         Eigen::Index c) const {
    if (v.is_string()) return Eigen::MatrixXd::Constant(r, c, number(v, ptr));
    if (!v.is_array() || static_cast<Eigen::Index>(v.size()) != r)
      fail(ptr, "expected a number or " + std::to_string(r) + " rows of " + std::to_string(c));
    Eigen::MatrixXd M(r, c);
    for (Eigen::Index i = 0; i < r; ++i) {
      const std::string pi = ptr + "/" + std::to_string(i);
      if (!v[i].is_array() || static_cast<Eigen::Index>(v[i].size()) != c)
        fail(pi, "expected a row of " + std::to_string(c) + " numbers");
      for (Eigen::Index j = 0; j < c; ++j) M(i, j) = number(v[i][j], pi + "/" + std::to_string(j));
    }
    return M;
  }
};

int index_of(const SignalList& list, const std::string& name, const std::string& what,
             const std::string& plant) {
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i].name == name) return static_cast<int>(i);
  std::string known;
  for (const auto& s : list) known += (known.empty() ? "" : ", ") + s.name;
  throw SignalError(plant + ": no " + what + " named '" + name + "' (has: " + known + ")");
}

struct Study {
  control::TuningProblem problem;
  control::SolverOptions solver;
  std::vector<std::string> measured, inputs;
  std::string history;
};

Study read_study(const std::string& path) {
  const YamlTree t = load_yaml_tree(path);
  Reader rd{t, path};
  const json& root = t.tree;
  if (!root.is_object()) rd.fail("", "expected a mapping with plants, measured, inputs, ...");
  Study s;
  const json* plants = rd.get(root, "plants");
  if (!plants || !plants->is_array() || plants->empty())
    rd.fail("/plants", "expected a list of plants");
  s.measured = rd.names(root.value("measured", json()), "/measured");
  s.inputs = rd.names(root.value("inputs", json()), "/inputs");
  const json perf = root.value("performance", json::object());
  const json effort = root.value("effort", json::object());
  if (!perf.is_object() || !effort.is_object())
    rd.fail("/performance", "performance and effort are mappings name: weight");
  const double intensity = rd.get(root, "disturbance_intensity")
                               ? rd.number(root["disturbance_intensity"], "/disturbance_intensity")
                               : 1.0;
  const auto base = std::filesystem::path(path).parent_path();
  for (std::size_t k = 0; k < plants->size(); ++k) {
    const std::string pk = "/plants/" + std::to_string(k);
    const json& pj = (*plants)[k];
    const json* f = rd.get(pj, "file");
    if (!f) rd.fail(pk, "expected 'file: STATE_SPACE_FILE'");
    const std::string file = (base / rd.text(*f, pk + "/file")).string();
    const StateSpace ss = read_state_space(file);
    control::H2Plant h;
    h.name = rd.get(pj, "name") ? rd.text(pj["name"], pk + "/name") : file;
    h.A = ss.A();
    h.B.resize(ss.num_states(), static_cast<Eigen::Index>(s.inputs.size()));
    std::vector<int> iu;
    for (std::size_t j = 0; j < s.inputs.size(); ++j) {
      iu.push_back(index_of(ss.inputs(), s.inputs[j], "input", h.name));
      h.B.col(j) = ss.B().col(iu.back());
    }
    h.C.resize(static_cast<Eigen::Index>(s.measured.size()), ss.num_states());
    for (std::size_t j = 0; j < s.measured.size(); ++j) {
      const int r = index_of(ss.outputs(), s.measured[j], "output", h.name);
      h.C.row(j) = ss.C().row(r);
      for (int u : iu)
        if (ss.D()(r, u) != 0)
          throw InputError(h.name + ": measured output '" + s.measured[j] +
                           "' has a direct feedthrough from a tuned input (D != 0): the static "
                           "loop would be algebraic; measure a signal without feedthrough");
    }
    h.G = ss.G();
    h.W = Eigen::MatrixXd::Identity(ss.num_disturbances(), ss.num_disturbances()) * intensity;
    const auto nz = static_cast<Eigen::Index>(perf.size() + effort.size());
    h.Cz = Eigen::MatrixXd::Zero(nz, ss.num_states());
    h.Dz = Eigen::MatrixXd::Zero(nz, h.B.cols());
    h.Wz = Eigen::MatrixXd::Zero(nz, nz);
    Eigen::Index z = 0;
    for (auto it = perf.begin(); it != perf.end(); ++it, ++z) {
      const int r = index_of(ss.outputs(), it.key(), "output", h.name);
      if (ss.H().row(r).cwiseAbs().maxCoeff() > 0)
        throw InputError(
            h.name + ": performance output '" + it.key() +
            "' has a disturbance feedthrough (H != 0): its white-noise RMS is infinite");
      h.Cz.row(z) = ss.C().row(r);
      for (std::size_t j = 0; j < iu.size(); ++j) h.Dz(z, j) = ss.D()(r, iu[j]);
      h.Wz(z, z) = rd.number(it.value(), "/performance/" + it.key());
    }
    for (auto it = effort.begin(); it != effort.end(); ++it, ++z) {
      bool found = false;
      for (std::size_t j = 0; j < s.inputs.size(); ++j)
        if (s.inputs[j] == it.key()) {
          h.Dz(z, j) = 1;
          found = true;
        }
      if (!found) rd.fail("/effort/" + it.key(), "not one of the tuned inputs");
      h.Wz(z, z) = rd.number(it.value(), "/effort/" + it.key());
    }
    if (nz == 0) rd.fail("/performance", "no performance outputs and no effort weights");
    if (h.G.cols() == 0)
      throw InputError(h.name + ": plant has no disturbance inputs for the H2 cost");
    s.problem.plants.push_back(h);
    s.problem.weights.push_back(rd.get(pj, "weight") ? rd.number(pj["weight"], pk + "/weight")
                                                     : 1.0);
  }
  const auto nu = static_cast<Eigen::Index>(s.inputs.size()),
             ny = static_cast<Eigen::Index>(s.measured.size());
  const json gain = root.value("gain", json::object());
  Eigen::MatrixXd K0 = Eigen::MatrixXd::Zero(nu, ny);
  if (const json* st = rd.get(gain, "start")) {
    if (st->is_string() && st->get<std::string>() == "lqr") {
      const auto& p = s.problem.plants.front();
      if (ny != p.A.rows() || std::abs(p.C.determinant()) < 1e-12)
        rd.fail("/gain/start", "'lqr' needs the measured outputs to determine the full state");
      const Eigen::MatrixXd Q = p.Cz.transpose() * p.Wz * p.Cz, R = p.Dz.transpose() * p.Wz * p.Dz;
      K0 = control::lqr_gain(p.A, p.B, Q, R) * p.C.inverse();
    } else {
      K0 = rd.matrix(*st, "/gain/start", nu, ny);
    }
  }
  s.problem.gain = control::StructuredGain::full(K0);
  if (const json* fr = rd.get(gain, "free")) {
    const Eigen::MatrixXd F = rd.matrix(*fr, "/gain/free", nu, ny);
    s.problem.gain.free = F.array() != 0.0;
  }
  if (const json* lo = rd.get(gain, "lower"))
    s.problem.gain.lower = rd.matrix(*lo, "/gain/lower", nu, ny);
  if (const json* up = rd.get(gain, "upper"))
    s.problem.gain.upper = rd.matrix(*up, "/gain/upper", nu, ny);
  if (const json* ag = rd.get(root, "aggregate")) {
    const std::string a = rd.text(*ag, "/aggregate");
    if (a == "max")
      s.problem.aggregate = control::Aggregate::smooth_max;
    else if (a != "sum")
      rd.fail("/aggregate", "found '" + a + "', expected sum or max");
  }
  const json constraints = root.value("constraints", json::object());
  if (const json* d = rd.get(constraints, "damping")) {
    control::DampingRequirement q;
    q.zeta_min =
        rd.get(*d, "zeta_min") ? rd.number((*d)["zeta_min"], "/constraints/damping/zeta_min") : -2;
    q.use_zeta = rd.get(*d, "zeta_min") != nullptr;
    q.use_alpha = rd.get(*d, "alpha") != nullptr;
    if (q.use_alpha) q.alpha = rd.number((*d)["alpha"], "/constraints/damping/alpha");
    if (rd.get(*d, "omega_min"))
      q.omega_min = rd.number((*d)["omega_min"], "/constraints/damping/omega_min");
    if (rd.get(*d, "omega_max"))
      q.omega_max = rd.number((*d)["omega_max"], "/constraints/damping/omega_max");
    if (rd.get(*d, "rho")) q.rho = rd.number((*d)["rho"], "/constraints/damping/rho");
    s.problem.damping = q;
  }
  const json solver = root.value("solver", json::object());
  if (const json* m = rd.get(solver, "method")) {
    const std::string v = rd.text(*m, "/solver/method");
    using control::SolverKind;
    if (v == "ipopt")
      s.solver.kind = SolverKind::ipopt;
    else if (v == "cobyla")
      s.solver.kind = SolverKind::cobyla;
    else if (v == "bobyqa")
      s.solver.kind = SolverKind::bobyqa;
    else if (v == "multistart")
      s.solver.kind = SolverKind::multistart;
    else
      rd.fail("/solver/method", "found '" + v + "', expected ipopt, cobyla, bobyqa or multistart");
  }
  if (rd.get(solver, "tolerance"))
    s.solver.tolerance = rd.number(solver["tolerance"], "/solver/tolerance");
  if (rd.get(solver, "max_iterations"))
    s.solver.max_iterations =
        static_cast<int>(rd.number(solver["max_iterations"], "/solver/max_iterations"));
  if (rd.get(solver, "starts"))
    s.solver.starts = static_cast<int>(rd.number(solver["starts"], "/solver/starts"));
  if (const json* h = rd.get(root, "history"))
    s.history = (base / rd.text(*h, "/history")).string();
  s.problem.check();
  return s;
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

void report(const Study& s, const Eigen::MatrixXd& K, const char* label) {
  for (const auto& p : s.problem.plants) {
    const auto h = control::evaluate_h2(p, K, false);
    std::cout << label << " plant " << p.name
              << ": J = " << (h.stable ? format_double(h.J) : "inf (unstable)")
              << ", max Re = " << format_double(h.max_real);
    if (s.problem.damping && h.stable) {
      const auto d = control::evaluate_damping(p, K, *s.problem.damping);
      std::cout << ", min zeta in band = " << format_double(d.min_zeta)
                << ", constraint = " << format_double(d.ks)
                << (d.ks > 1e-6    ? " (violated)"
                    : d.ks > -1e-2 ? " (active)"
                                   : "");
    }
    std::cout << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "ase-tune: structured output-feedback gain tuning (Ipopt / NLopt), or an LQR design"};
  ase::tool::setup_app(
      app, "ase-tune tune.yaml -o result.yaml   |   ase-tune --lqr plant.yaml --q 1,1,1,1 --r 0.1");
  std::string file, output, lqr_plant, qs, rs;
  bool quiet = false;
  app.add_option("TUNE", file, "tuning file (YAML, docs/control.md)");
  app.add_option("-o,--output", output, "result file (YAML); default stdout");
  app.add_option("--lqr", lqr_plant, "state-space file: print the LQR gain u = K x instead");
  app.add_option("--q", qs, "--lqr: diagonal state weights, comma-separated");
  app.add_option("--r", rs, "--lqr: diagonal input weights, comma-separated");
  app.add_flag("--quiet", quiet, "no progress on stderr");
  return ase::tool::run(app, argc, argv, [&] {
    auto diag = [](const std::string& text, int n, const char* opt) {
      std::vector<double> v;
      std::stringstream ss(text);
      std::string item;
      while (std::getline(ss, item, ',')) {
        double d = 0;
        if (!ase::parse_double(item, d))
          throw ase::InputError(std::string(opt) + ": '" + item + "' is not a number");
        v.push_back(d);
      }
      if (static_cast<int>(v.size()) != n)
        throw ase::InputError(std::string(opt) + ": " + std::to_string(v.size()) +
                              " weights, expected " + std::to_string(n));
      return Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(v.data(), n)).asDiagonal().toDenseMatrix();
    };
    std::ostringstream out;
    if (!lqr_plant.empty()) {
      const auto ss = ase::read_state_space(lqr_plant);
      const Eigen::MatrixXd K = ase::control::lqr_gain(
          ss.A(), ss.B(), diag(qs, ss.num_states(), "--q"), diag(rs, ss.num_inputs(), "--r"));
      out << "# LQR gain u = K x (inputs x states of " << lqr_plant << ")\nparameters:\n  K: ";
      write_matrix(out, K);
      out << "\nstatus: ok\n";
    } else {
      if (file.empty()) throw ase::InputError("ase-tune: give a tuning file or --lqr PLANT");
      const Study s = read_study(file);
      report(s, s.problem.gain.value, "before");
      auto opts = s.solver;
      if (ase::tool::progress_enabled(quiet))
        opts.progress = [](int it, double f) {
          std::cerr << "\riteration " << it << "  objective " << f << "   " << std::flush;
        };
      const auto r = ase::control::solve(s.problem, opts);
      if (opts.progress) std::cerr << "\n";
      report(s, r.gain, "after");
      std::cout << "status: " << r.status << " (" << r.evaluations << " evaluations, "
                << r.gradient_evaluations << " with gradient)\n";
      out << "parameters:\n  K: ";
      write_matrix(out, r.gain);
      out << "\nobjective: " << ase::format_double(r.objective) << "\nconstraints:\n";
      for (Eigen::Index i = 0; i < r.constraints.size(); ++i)
        out << "  \"" << s.problem.plants[i].name << "\": " << ase::format_double(r.constraints(i))
            << "\n";
      if (r.constraints.size() == 0) out << "  {}\n";
      out << "status: {success: " << (r.success ? "true" : "false") << ", message: \"" << r.status
          << "\", evaluations: " << r.evaluations << "}\n";
      if (!s.history.empty())
        ase::write_text_atomically(s.history, [&](std::ostream& h) {
          h << "iteration,evaluations,objective,max_constraint\n";
          for (const auto& row : r.history)
            h << row.iteration << "," << row.evaluations << "," << ase::format_double(row.objective)
              << "," << ase::format_double(row.max_constraint) << "\n";
        });
      if (!r.success) {
        if (!output.empty())
          ase::write_text_atomically(output, [&](std::ostream& o) { o << out.str(); });
        throw ase::NumericalError("optimizer failed: " + r.status +
                                  "; best point written with status");
      }
    }
    if (output.empty())
      std::cout << out.str();
    else
      ase::write_text_atomically(output, [&](std::ostream& o) { o << out.str(); });
  });
}
