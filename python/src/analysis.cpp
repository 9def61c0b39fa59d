// Analyses: modes, frequency response, gust RMS, LQR, root loci, balanced reduction. Each call
// converts its arguments, releases the GIL around the library call, and returns a dict of NumPy
// arrays that python/asekit/__init__.py wraps in a small result object.

#include <cmath>

#include "asekit/analysis/frequency_response.hpp"
#include "asekit/analysis/gain_loop.hpp"
#include "asekit/analysis/gust_rms.hpp"
#include "asekit/analysis/modes.hpp"
#include "asekit/analysis/sweep.hpp"
#include "bindings.hpp"
#include "asekit/core/error.hpp"
#include "asekit/linalg/riccati.hpp"
#include "asekit/reduce/balanced.hpp"

namespace asepy {

namespace {

using namespace pybind11::literals;
using ase::Matrix;
using ase::StateSpace;

py::dict modes(const py::object& model, int max_dominant, double dominant_fraction,
               bool eigenvectors) {
  ase::ModalOptions o;
  o.max_dominant = max_dominant;
  o.dominant_fraction = dominant_fraction;
  o.eigenvectors = eigenvectors;
  ase::SignalList states;
  Matrix A;
  if (py::isinstance<StateSpace>(model)) {
    const auto& sys = model.cast<const StateSpace&>();
    A = sys.A();
    states = sys.states();
  } else {
    A = to_matrix(model, "A");
    ase::require_finite(A, "A");
    states = ase::default_signals("x", static_cast<int>(A.rows()));
  }
  ase::ModalResult r;
  {
    py::gil_scoped_release release;
    r = ase::modal_analysis(A, o);
  }
  if (!r.ok()) throw ase::NumericalError(r.message);
  const auto nm = static_cast<Eigen::Index>(r.modes.size());
  ase::ComplexVector lambda(nm);
  ase::Vector f(nm), fd(nm), zeta(nm);
  Matrix part(nm, A.rows());
  ase::ComplexMatrix vectors(eigenvectors ? A.rows() : 0, eigenvectors ? nm : 0);
  py::list dominant, dominant_text;
  for (Eigen::Index k = 0; k < nm; ++k) {
    const auto& md = r.modes[static_cast<std::size_t>(k)];
    lambda(k) = md.eigenvalue;
    f(k) = md.frequency_hz;
    fd(k) = md.damped_frequency_hz;
    zeta(k) = md.damping;
    part.row(k) = md.participation.transpose();
    if (eigenvectors) vectors.col(k) = md.right_vector;
    py::list d;
    for (const auto& s : md.dominant)
      d.append(py::make_tuple(states[static_cast<std::size_t>(s.state)].name, s.share));
    dominant.append(d);
    dominant_text.append(ase::dominant_states_text(md, states));
  }
  py::dict out("eigenvalues"_a = to_numpy(lambda), "frequency_hz"_a = to_numpy(f),
               "damped_frequency_hz"_a = to_numpy(fd), "damping"_a = to_numpy(zeta),
               "participation"_a = to_numpy(part), "dominant"_a = dominant,
               "dominant_states"_a = dominant_text, "state_names"_a = names_of(states));
  out["right_vectors"] = eigenvectors ? py::object(to_numpy(vectors)) : py::object(py::none());
  return out;
}

py::dict frequency_response(const StateSpace& sys, const py::object& omega,
                            const py::object& inputs, const py::object& outputs) {
  const std::vector<double> w = to_vector(omega, "omega");
  ase::SignalList all = sys.inputs();
  all.insert(all.end(), sys.disturbances().begin(), sys.disturbances().end());
  const auto in = ase::select_signals(all, selection_text(inputs), "input or disturbance");
  const auto out = ase::select_signals(sys.outputs(), selection_text(outputs), "output");
  std::vector<ase::ComplexMatrix> g;
  {
    py::gil_scoped_release release;
    g = ase::frequency_response(sys, in, out, w);
  }
  py::array_t<std::complex<double>> resp({static_cast<py::ssize_t>(w.size()),
                                          static_cast<py::ssize_t>(out.size()),
                                          static_cast<py::ssize_t>(in.size())});
  auto r = resp.mutable_unchecked<3>();
  for (std::size_t k = 0; k < g.size(); ++k)
    for (Eigen::Index i = 0; i < g[k].rows(); ++i)
      for (Eigen::Index j = 0; j < g[k].cols(); ++j)
        r(static_cast<py::ssize_t>(k), i, j) = g[k](i, j);
  // Unwrapped phase per (output, input) pair along the frequency axis (library's unwrapping).
  py::array_t<double> phase({static_cast<py::ssize_t>(w.size()),
                             static_cast<py::ssize_t>(out.size()),
                             static_cast<py::ssize_t>(in.size())});
  auto ph = phase.mutable_unchecked<3>();
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t j = 0; j < in.size(); ++j) {
      std::vector<std::complex<double>> v;
      for (const auto& gk : g)
        v.push_back(gk(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
      const auto p = ase::unwrapped_phase(v);
      for (std::size_t k = 0; k < p.size(); ++k)
        ph(static_cast<py::ssize_t>(k), static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) =
            p[k];
    }
  py::list in_names, out_names;
  for (int k : in) in_names.append(all[static_cast<std::size_t>(k)].name);
  for (int k : out) out_names.append(sys.outputs()[static_cast<std::size_t>(k)].name);
  return py::dict("omega"_a = to_numpy(w), "response"_a = resp, "phase"_a = phase,
                  "input_names"_a = in_names, "output_names"_a = out_names);
}

py::object method_dict(const std::optional<ase::MethodResult>& r) {
  if (!r) return py::none();
  std::vector<double> rms, abar, rate, n0;
  for (const auto& o : r->outputs) {
    rms.push_back(o.rms);
    abar.push_back(o.abar);
    rate.push_back(o.rate_rms);
    n0.push_back(o.n0);
  }
  return py::dict("method"_a = r->method, "rms"_a = to_numpy(rms), "abar"_a = to_numpy(abar),
                  "rate_rms"_a = to_numpy(rate), "n0"_a = to_numpy(n0),
                  "covariance"_a = to_numpy(r->covariance),
                  "correlation"_a = to_numpy(r->correlation),
                  "error_estimate"_a = r->error_estimate, "evaluations"_a = r->evaluations,
                  "converged"_a = r->converged);
}

py::dict gust_rms(const StateSpace& sys, const py::object& velocity, const std::string& spectrum,
                  double scale_length, double sigma, const py::object& outputs,
                  const std::string& gust_input, const py::object& exclude_states,
                  const std::string& method, int vk_order, double rtol, double stability_margin) {
  ase::GustPlantOptions po;
  po.gust_input = gust_input;
  po.outputs = selection_text(outputs);
  po.exclude_states = selection_text(exclude_states);
  po.stability_margin = stability_margin;
  const ase::GustPlant plant = ase::extract_gust_plant(sys, po);
  double v = 0.0;  // as ase-gust: the given speed, else the model's operating point V
  if (!velocity.is_none())
    v = velocity.cast<double>();
  else if (auto opv = sys.operating_point().get(ase::op::velocity))
    v = *opv;
  const ase::Turbulence t{ase::spectrum_from_string(spectrum), scale_length, sigma, v};
  ase::GustOptions o;
  o.method = ase::method_from_string(method);
  o.von_karman_order = vk_order;
  o.relative_tolerance = rtol;
  ase::GustResult r;
  {
    py::gil_scoped_release release;
    r = ase::gust_response(plant, t, o);
  }
  return py::dict(
      "output_names"_a = plant.output_names, "output_units"_a = plant.output_units,
      "gust_input"_a = plant.gust_input, "state_names"_a = plant.state_names,
      "warnings"_a = plant.warnings,
      "turbulence"_a = py::dict("spectrum"_a = std::string(ase::to_string(t.kind)),
                                "scale_length"_a = t.scale_length, "sigma"_a = t.sigma,
                                "velocity"_a = t.velocity),
      "primary"_a = method_dict(std::optional<ase::MethodResult>(r.primary())),
      "lyapunov"_a = method_dict(r.lyapunov), "frequency"_a = method_dict(r.frequency),
      "rms_relative_difference"_a = to_numpy(r.rms_relative_difference),
      "filter"_a = r.filter ? py::object(py::dict("description"_a = r.filter->description,
                                                  "variance_ratio"_a = r.filter->variance_ratio,
                                                  "zeros"_a = to_numpy(r.filter->zeros),
                                                  "poles"_a = to_numpy(r.filter->poles)))
                            : py::object(py::none()));
}

py::dict lqr(const py::object& A, const py::object& B, const py::object& Q, const py::object& R) {
  const Matrix a = to_matrix(A, "A"), b = to_matrix(B, "B"), q = to_matrix(Q, "Q"),
               r = to_matrix(R, "R");
  ase::LqrResult l;
  {
    py::gil_scoped_release release;
    l = ase::lqr(a, b, q, r);
  }
  if (!l.riccati.ok())
    throw ase::NumericalError("LQR design failed: SB02MD " +
                              std::string(ase::to_string(l.riccati.status)));
  return py::dict("K"_a = to_numpy(l.K), "X"_a = to_numpy(l.riccati.X),
                  "closed_loop_eigenvalues"_a = to_numpy(l.riccati.closed_loop_eigenvalues),
                  "rcond"_a = l.riccati.rcond, "residual"_a = l.riccati.residual);
}

std::vector<std::string> name_list(const py::handle& obj, const std::string& what) {
  if (py::isinstance<py::str>(obj)) return {obj.cast<std::string>()};
  try {
    return obj.cast<std::vector<std::string>>();
  } catch (const py::cast_error&) {
    throw ase::InputError(what + ": expected a name or a list of names");
  }
}

py::dict root_locus(const StateSpace& sys, const py::object& gains, const py::object& outputs,
                    const py::object& inputs, const py::object& K, int threads) {
  ase::GainLoop loop;
  loop.outputs = outputs.is_none() ? std::vector<std::string>{sys.outputs().at(0).name}
                                   : name_list(outputs, "outputs");
  loop.inputs = inputs.is_none() ? std::vector<std::string>{sys.inputs().at(0).name}
                                 : name_list(inputs, "inputs");
  for (const auto& o : loop.outputs) ase::require_signal(sys.outputs(), o, "output");
  for (const auto& i : loop.inputs) ase::require_signal(sys.inputs(), i, "input");
  const auto ni = static_cast<Eigen::Index>(loop.inputs.size());
  const auto no = static_cast<Eigen::Index>(loop.outputs.size());
  loop.K = K.is_none() ? Matrix(Matrix::Identity(ni, no)) : to_matrix(K, "K");
  ase::require_finite(loop.K, "K");
  const std::vector<double> k = to_vector(gains, "gains");
  ase::SweepOptions o;
  o.threads = threads;
  ase::SweepResult r;
  {
    py::gil_scoped_release release;
    r = ase::sweep_eigenvalues(ase::gain_loop_state_matrix(sys, loop), k, o);
  }
  std::vector<double> cb, cp, cw, cf, cd;
  for (const auto& c : r.crossings) {
    cb.push_back(c.branch);
    cp.push_back(c.parameter);
    cw.push_back(c.omega);
    cf.push_back(c.frequency_hz());
    cd.push_back(c.direction);
  }
  std::vector<double> refined(r.refined.begin(), r.refined.end());
  return py::dict("gains"_a = to_numpy(r.parameters), "refined"_a = to_numpy(refined),
                  "eigenvalues"_a = to_numpy(r.eigenvalues), "evaluations"_a = r.evaluations,
                  "crossings"_a = py::dict(
                      "branch"_a = to_numpy(cb), "gain"_a = to_numpy(cp), "omega"_a = to_numpy(cw),
                      "frequency_hz"_a = to_numpy(cf), "direction"_a = to_numpy(cd)),
                  "outputs"_a = loop.outputs, "inputs"_a = loop.inputs, "K"_a = to_numpy(loop.K));
}

py::dict reduce(const StateSpace& sys, const py::object& order, const py::object& tolerance,
                const std::string& method, const py::object& alpha) {
  ase::BalancedOptions o;
  if (method == "balanced")
    o.method = ase::BalancedMethod::truncation;
  else if (method == "spa")
    o.method = ase::BalancedMethod::singular_perturbation;
  else
    throw ase::InputError("method: '" + method + "' (expected balanced or spa)");
  if (!order.is_none()) o.order = order.cast<int>();
  if (!tolerance.is_none()) o.tolerance = tolerance.cast<double>();
  if (!alpha.is_none()) o.alpha = alpha.cast<double>();
  std::optional<ase::ReductionResult> r;
  {
    py::gil_scoped_release release;
    r = ase::balanced_reduce(sys, o);
  }
  return py::dict("model"_a = r->model, "method"_a = r->method, "hsv"_a = to_numpy(r->hsv),
                  "num_unstable"_a = r->num_unstable, "alpha"_a = r->alpha, "bound"_a = r->bound);
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def("_modes", &modes, "model"_a, "max_dominant"_a, "dominant_fraction"_a, "eigenvectors"_a);
  m.def("_frequency_response", &frequency_response, "model"_a, "omega"_a, "inputs"_a, "outputs"_a);
  m.def("_gust_rms", &gust_rms, "model"_a, "velocity"_a, "spectrum"_a, "scale_length"_a, "sigma"_a,
        "outputs"_a, "gust_input"_a, "exclude_states"_a, "method"_a, "vk_order"_a, "rtol"_a,
        "stability_margin"_a);
  m.def("_lqr", &lqr, "A"_a, "B"_a, "Q"_a, "R"_a);
  m.def("_root_locus", &root_locus, "model"_a, "gains"_a, "outputs"_a, "inputs"_a, "K"_a,
        "threads"_a);
  m.def("_reduce", &reduce, "model"_a, "order"_a, "tolerance"_a, "method"_a, "alpha"_a);
}

}  // namespace asepy
