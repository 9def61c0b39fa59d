// The library calls behind ase-fit (aero/fit_run.hpp), ase-flutter (aeroelastic/flutter_run.hpp)
// and ase-dlm (panel/dlm_run.hpp, panel/dlm_gaf.hpp), and the GAF reader they share.
// Sweeps run through run_interruptible (Ctrl-C).

#include "asekit/aero/fit_file.hpp"
#include "asekit/aero/fit_run.hpp"
#include "asekit/aero/gaf_file.hpp"
#include "asekit/aeroelastic/flutter_run.hpp"
#include "asekit/core/error.hpp"
#include "asekit/panel/dlm_run.hpp"
#include "bindings.hpp"
#include "interrupt.hpp"

namespace asepy {

using namespace pybind11::literals;

namespace {

// A stack of complex matrices as one (count, rows, cols) array.
py::array_t<std::complex<double>> stack(const std::vector<ase::ComplexMatrix>& m, Eigen::Index rows,
                                        Eigen::Index cols) {
  py::array_t<std::complex<double>> a({static_cast<py::ssize_t>(m.size()),
                                       static_cast<py::ssize_t>(rows),
                                       static_cast<py::ssize_t>(cols)});
  auto w = a.mutable_unchecked<3>();
  for (std::size_t k = 0; k < m.size(); ++k)
    for (Eigen::Index i = 0; i < rows; ++i)
      for (Eigen::Index j = 0; j < cols; ++j) w(static_cast<py::ssize_t>(k), i, j) = m[k](i, j);
  return a;
}

py::array_t<double> stack(const std::vector<ase::Matrix>& m, Eigen::Index rows) {
  const Eigen::Index cols = m.empty() ? 0 : m.front().cols();
  py::array_t<double> a({static_cast<py::ssize_t>(m.size()), static_cast<py::ssize_t>(rows),
                         static_cast<py::ssize_t>(cols)});
  auto w = a.mutable_unchecked<3>();
  for (std::size_t k = 0; k < m.size(); ++k)
    for (Eigen::Index i = 0; i < rows; ++i)
      for (Eigen::Index j = 0; j < cols; ++j) w(static_cast<py::ssize_t>(k), i, j) = m[k](i, j);
  return a;
}

py::dict gaf_table_dict(const ase::GafTable& t) {
  const Eigen::Index n = t.num_modes();
  return py::dict(
      "mach"_a = t.mach, "k"_a = to_numpy(t.k), "reference_length"_a = t.reference_length,
      "reference"_a = t.reference_kind == ase::ReferenceLength::semichord ? "semichord" : "chord",
      "semichord"_a = t.semichord(), "qhh"_a = stack(t.qhh, n, n),
      "qhc"_a = stack(t.qhc, n, t.num_controls()), "qhg"_a = stack(t.qhg, n, t.num_gusts()),
      "mode_names"_a = to_list(t.mode_names), "control_names"_a = to_list(t.control_names),
      "gust_names"_a = to_list(t.gust_names), "source"_a = t.source);
}

py::list gaf_set_list(const ase::GafSet& set) {
  py::list l;
  for (const auto& t : set.tables) l.append(gaf_table_dict(t));
  return l;
}

py::list read_gaf(const std::string& path) {
  ase::GafSet set;
  {
    py::gil_scoped_release release;
    set = ase::read_gaf_source(path);
  }
  return gaf_set_list(set);
}

py::dict fit_gaf(const std::string& source, const std::string& method, int num_lags,
                 const std::vector<double>& lags, const std::string& lag_rule,
                 const std::vector<double>& gust_lags, bool optimize,
                 const std::vector<double>& lag_bounds, double exact_at, bool use_a2,
                 bool exact_zero, bool normalize, double mach, const std::string& output) {
  ase::FitRun run;
  run.source = source;
  run.mach = mach;
  ase::FitOptions& o = run.options;
  o.method = ase::fit_method_from_string(method);
  o.num_lags = num_lags;
  o.lags = lags;
  o.gust_lags = gust_lags;
  if (lag_rule != "roger" && lag_rule != "karpel")
    throw ase::InputError("lag_rule: found '" + lag_rule + "', expected roger or karpel");
  o.lag_rule =
      lag_rule == "karpel" ? ase::FitOptions::LagRule::karpel : ase::FitOptions::LagRule::roger;
  o.exact_at_zero = exact_zero;
  o.exact_at_k = exact_at;
  o.use_a2 = use_a2;
  o.normalize_elements = normalize;
  run.optimize_lags = optimize;
  if (!lag_bounds.empty()) {
    if (lag_bounds.size() != 2)
      throw ase::InputError("lag_bounds: expected (lower, upper), got " +
                            std::to_string(lag_bounds.size()) + " values");
    run.bounds.lower = lag_bounds[0];
    run.bounds.upper = lag_bounds[1];
  }
  ase::FitRunResult r;
  {
    py::gil_scoped_release release;
    r = ase::run_fit(run);
    if (!output.empty())
      ase::write_rational_fit(r.fit, output,
                              {source, r.report.weighted_error, r.report.max_normalized_error});
  }
  const ase::RationalFit& f = r.fit;
  const auto real = f.lag_realization();
  py::list elements;
  py::dict report("weighted_error"_a = r.report.weighted_error,
                  "max_normalized_error"_a = r.report.max_normalized_error,
                  "rms_normalized_error"_a = r.report.rms_normalized_error,
                  "worst_element"_a = r.report.worst_element);
  {
    std::vector<double> mm, me, re, ne;
    py::list rows, cols;
    for (const auto& e : r.report.elements) {
      rows.append(e.row_name);
      cols.append(e.column_name);
      mm.push_back(e.max_magnitude);
      me.push_back(e.max_error);
      re.push_back(e.rms_error);
      ne.push_back(e.normalized_error);
    }
    report["elements"] = py::dict("row"_a = rows, "column"_a = cols, "max_abs"_a = to_numpy(mm),
                                  "max_error"_a = to_numpy(me), "rms_error"_a = to_numpy(re),
                                  "normalized_error"_a = to_numpy(ne));
  }
  py::dict out("method"_a = ase::to_string(f.method), "mach"_a = f.mach,
               "semichord"_a = f.semichord, "mode_names"_a = to_list(f.mode_names),
               "control_names"_a = to_list(f.control_names), "gust_names"_a = to_list(f.gust_names),
               "A0"_a = to_numpy(f.A0), "A1"_a = to_numpy(f.A1), "A2"_a = to_numpy(f.A2),
               "lags"_a = to_numpy(f.lags), "lag_matrices"_a = stack(f.lag_matrices, f.num_modes()),
               "gust_lags"_a = to_numpy(f.gust_lags),
               "gust_lag_matrices"_a = stack(f.gust_lag_matrices, f.num_modes()),
               "D"_a = to_numpy(real.D), "R"_a = to_numpy(real.R), "E"_a = to_numpy(real.E),
               "num_aero_states"_a = f.num_aero_states(), "report"_a = report,
               "table"_a = gaf_table_dict(r.table));
  if (r.optimization)
    out["optimization"] = py::dict("initial_error"_a = r.optimization->initial_error,
                                   "final_error"_a = r.optimization->final_error,
                                   "evaluations"_a = r.optimization->evaluations,
                                   "status"_a = r.optimization->status);
  else
    out["optimization"] = py::none();
  return out;
}

py::dict flutter_file(const std::string& model, const std::string& sweep, const std::string& at,
                      const std::string& method, const std::string& interpolation, double density) {
  return document_to_dict(run_interruptible("flutter sweep", [&](const Interrupt& stop) {
    ase::FlutterRun run{
        model, sweep, at, method, interpolation, density, [&stop] { stop.check(); }};
    return ase::run_flutter(run).document;
  }));
}

py::list dlm_file(const std::string& deck, const std::string& modes_file,
                  const std::vector<double>& machs, const std::vector<double>& ks,
                  const std::string& kernel, const std::string& integrals, int threads, bool gust,
                  const std::string& output) {
  const ase::GafSet set = run_interruptible("(Mach, k) pairs", [&](const Interrupt& stop) {
    const ase::DlmSetup d =
        ase::dlm_setup({deck, modes_file, machs, ks, kernel, integrals, threads, gust});
    ase::GafSet s = ase::dlm_gaf_set(d.model, d.pairs, d.options,
                                     [&stop](int done, int total) { stop.step(done, total); });
    if (!output.empty()) ase::write_gaf_set(s, output);
    return s;
  });
  return gaf_set_list(set);
}

}  // namespace

void bind_aero(py::module_& m) {
  m.def("_read_gaf", &read_gaf, "path"_a);
  m.def("_fit_gaf", &fit_gaf, "source"_a, "method"_a, "num_lags"_a, "lags"_a, "lag_rule"_a,
        "gust_lags"_a, "optimize"_a, "lag_bounds"_a, "exact_at"_a, "use_a2"_a, "exact_zero"_a,
        "normalize"_a, "mach"_a, "output"_a);
  m.def("_flutter_file", &flutter_file, "model"_a, "sweep"_a, "at"_a, "method"_a, "interpolation"_a,
        "density"_a);
  m.def("_dlm_file", &dlm_file, "deck"_a, "modes"_a, "mach"_a, "k"_a, "kernel"_a, "integrals"_a,
        "threads"_a, "gust"_a, "output"_a);
}

}  // namespace asepy
