// The library calls behind ase-linearize, ase-rlocus, ase-gust and ase-tune
// (kinds/model_linearization.hpp, kinds/root_locus_study.hpp, kinds/gust_run.hpp,
// control/tuning_spec.hpp). Except linearize (a model), each returns a ResultDocument
// (core/result_table.hpp), converted here to a dict {"tool", "metadata", "tables"} whose tables
// are dicts of equal-length columns (NumPy float arrays for numeric columns, lists of str
// otherwise, NaN for a missing number), so pandas.DataFrame(doc["tables"][NAME]) is the table.

#include <cmath>
#include <limits>

#include "asekit/control/tuning_solvers.hpp"
#include "asekit/control/tuning_spec.hpp"
#include "asekit/core/error.hpp"
#include "asekit/kinds/gust_run.hpp"
#include "asekit/kinds/model_kinds.hpp"
#include "asekit/kinds/model_linearization.hpp"
#include "asekit/kinds/root_locus_study.hpp"
#include "bindings.hpp"
#include "interrupt.hpp"

namespace asepy {

using namespace pybind11::literals;

namespace {

bool numeric_column(const ase::ResultTable& t, std::size_t j) {
  for (const auto& row : t.rows) {
    const auto& c = row[j];
    if (std::holds_alternative<std::string>(c) || std::holds_alternative<bool>(c)) return false;
  }
  return true;
}

}  // namespace

py::dict table_to_dict(const ase::ResultTable& t) {
  py::dict columns;
  for (std::size_t j = 0; j < t.columns.size(); ++j) {
    if (numeric_column(t, j)) {
      py::array_t<double> a(static_cast<py::ssize_t>(t.rows.size()));
      auto v = a.mutable_unchecked<1>();
      for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const auto& c = t.rows[r][j];
        v(static_cast<py::ssize_t>(r)) = std::holds_alternative<double>(c) ? std::get<double>(c)
                                         : std::holds_alternative<long long>(c)
                                             ? static_cast<double>(std::get<long long>(c))
                                             : std::numeric_limits<double>::quiet_NaN();
      }
      columns[py::str(t.columns[j].name)] = a;
    } else {
      py::list l;
      for (const auto& row : t.rows) {
        const auto& c = row[j];
        if (const auto* s = std::get_if<std::string>(&c))
          l.append(*s);
        else if (const auto* b = std::get_if<bool>(&c))
          l.append(*b);
        else if (const auto* d = std::get_if<double>(&c))
          l.append(*d);
        else if (const auto* i = std::get_if<long long>(&c))
          l.append(*i);
        else
          l.append(py::none());
      }
      columns[py::str(t.columns[j].name)] = l;
    }
  }
  return columns;
}

py::dict document_to_dict(const ase::ResultDocument& d) {
  py::dict metadata, tables, units;
  for (const auto& [k, v] : d.metadata) metadata[py::str(k)] = v;
  for (const auto& t : d.tables) {
    tables[py::str(t.name)] = table_to_dict(t);
    py::dict u;
    for (const auto& c : t.columns) u[py::str(c.name)] = c.unit;
    units[py::str(t.name)] = u;
  }
  return py::dict("tool"_a = d.tool, "metadata"_a = metadata, "tables"_a = tables,
                  "units"_a = units);
}

namespace {

py::dict root_locus_file(const std::string& model, const std::string& sweep, bool logarithmic,
                         const std::string& feedback, const std::string& at, bool continuation,
                         int track, int threads, bool zeros) {
  ase::RootLocusRequest q;
  q.model = model;
  q.sweep = sweep;
  q.logarithmic = logarithmic;
  q.feedback = feedback;
  q.at = at;
  q.options.continuation = continuation;
  q.options.track = track;
  q.options.threads = threads;
  q.options.zeros = zeros;
  return document_to_dict(run_interruptible("root-locus points", [&](const Interrupt& stop) {
    q.options.progress = [&stop](std::size_t done, std::size_t total) {
      stop.step(static_cast<long long>(done), static_cast<long long>(total));
    };
    return ase::root_locus(q).document;
  }));
}

py::dict root_locus_study_file(const std::string& file, int threads) {
  return document_to_dict(run_interruptible("study cases", [&](const Interrupt& stop) {
    return ase::root_locus_study(file, threads,
                                 [&stop](int done, int total) { stop.step(done, total); })
        .document;
  }));
}

py::dict gust_file(const std::string& plant, const std::string& at, const std::string& outputs,
                   const std::string& gust_input, const std::string& exclude_states,
                   const std::string& spectrum, double scale_length, double sigma, double velocity,
                   bool covariance, bool discrete, const std::string& gradients, double u_ref,
                   double altitude) {
  ase::GustRunSpec s;
  s.plant = plant;
  s.at = at;
  s.plant_options.outputs = outputs;
  s.plant_options.gust_input = gust_input;
  s.plant_options.exclude_states = exclude_states;
  s.spectrum = spectrum;
  s.scale_length = scale_length;
  s.sigma = sigma;
  s.velocity = velocity;
  s.covariance = covariance;
  s.discrete = discrete;
  s.gradients = gradients;
  s.u_ref = u_ref;
  s.altitude = altitude;
  ase::ResultDocument d;
  {
    py::gil_scoped_release release;
    d = ase::run_gust(s);
  }
  return document_to_dict(d);
}

py::dict gust_study_file(const std::string& file, int threads) {
  return document_to_dict(run_interruptible("study cases", [&](const Interrupt& stop) {
    return ase::run_gust_study_file(file, {}, threads,
                                    [&stop](int done, int total) { stop.step(done, total); });
  }));
}

// A tuning specification (a file, or a dict as JSON text with `name` standing for the file),
// built, solved, its files written and reported as ase-tune does.
py::dict tune_spec(const std::string& file, const std::string& json_text) {
  struct Tuned {
    ase::ResultDocument doc;
    bool success = false, infeasible = false;
    std::string status;
  };
  const Tuned t = run_interruptible("tuning iteration", [&](const Interrupt& stop) {
    const ase::TuningSpec spec = json_text.empty()
                                     ? ase::read_tuning_spec(file)
                                     : ase::read_tuning_spec(ase::Document::parse(
                                           json_text, file, ase::Document::Syntax::json));
    const auto study = ase::build_tuning_study(spec, ase::open_relinearizable);
    auto options = study.solver;
    options.progress = [&stop](int iteration, double) { stop.step(iteration, 0); };
    const auto r = ase::solve(study.problem, options);
    ase::write_tuning_files(study, r);
    return Tuned{ase::tuning_report(study, &r), r.success, r.infeasible, r.status};
  });
  py::dict out = document_to_dict(t.doc);
  out["success"] = t.success;
  out["infeasible"] = t.infeasible;
  out["status"] = t.status;
  return out;
}

py::tuple linearize_file(const std::string& path, const std::string& at, int azimuths,
                         bool finite_differences, bool direct_deflection, bool open_loop) {
  ase::ModelLinearizationOptions o;
  o.at = at;
  o.azimuths = azimuths;
  o.finite_differences = finite_differences;
  o.direct_deflection = direct_deflection;
  o.open_loop = open_loop;
  ase::ModelLinearization r;
  {
    py::gil_scoped_release release;
    r = ase::linearize_model_file(path, o);
  }
  py::list warnings;
  for (const auto& w : r.warnings) warnings.append(w);
  return py::make_tuple(
      std::visit([](auto&& m) -> py::object { return py::cast(std::move(m)); }, r.model), warnings,
      r.summary);
}

}  // namespace

void bind_studies(py::module_& m) {
  m.def("_root_locus_file", &root_locus_file, "model"_a, "sweep"_a, "logarithmic"_a, "feedback"_a,
        "at"_a, "continuation"_a, "track"_a, "threads"_a, "zeros"_a);
  m.def("_root_locus_study", &root_locus_study_file, "file"_a, "threads"_a);
  m.def("_gust_file", &gust_file, "plant"_a, "at"_a, "outputs"_a, "gust_input"_a,
        "exclude_states"_a, "spectrum"_a, "scale_length"_a, "sigma"_a, "velocity"_a, "covariance"_a,
        "discrete"_a, "gradients"_a, "u_ref"_a, "altitude"_a);
  m.def("_gust_study", &gust_study_file, "file"_a, "threads"_a);
  m.def("_tune_spec", &tune_spec, "file"_a, "json_text"_a);
  m.def("_linearize_file", &linearize_file, "path"_a, "at"_a, "azimuths"_a, "finite_differences"_a,
        "direct_deflection"_a, "open_loop"_a);
}

}  // namespace asepy
