// The library calls behind ase-periodic (periodic/periodic_run.hpp), ase-trim
// (rotor/trim_report.hpp), ase-simulate (rotor/rotor_simulation.hpp) and ase-beam
// (structure/structural_report.hpp); results as the tools' tables (document_to_dict).

#include <cmath>

#include "asekit/core/error.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/periodic/periodic_run.hpp"
#include "asekit/rotor/rotor_file.hpp"
#include "asekit/rotor/rotor_simulation.hpp"
#include "asekit/rotor/trim_report.hpp"
#include "asekit/structure/structural_report.hpp"
#include "bindings.hpp"
#include "interrupt.hpp"

namespace asepy {

using namespace pybind11::literals;

namespace {

// {name: value} (in the dict's order) as the (name, value) pairs the tools parse from
// "name=value,..." texts.
std::vector<std::pair<std::string, double>> named_values(const py::handle& obj,
                                                         const std::string& what) {
  std::vector<std::pair<std::string, double>> out;
  if (obj.is_none()) return out;
  if (!py::isinstance<py::dict>(obj))
    throw ase::InputError(what + ": expected a dict {name: number}");
  for (const auto& [key, value] : obj.cast<py::dict>()) {
    const std::string name = py::str(key);
    double v = 0;
    try {
      v = value.cast<double>();
    } catch (const py::cast_error&) {
      throw ase::InputError(what + "['" + name + "']: expected a number, got " +
                            std::string(py::str(py::repr(value))));
    }
    if (!std::isfinite(v))
      throw ase::InputError(what + "['" + name + "'] = " + std::to_string(v) + " is not finite");
    out.emplace_back(name, v);
  }
  return out;
}

ase::RotorSpec rotor_spec(const std::string& path,
                          const std::vector<std::pair<std::string, double>>& at) {
  ase::RotorSpec spec = ase::read_rotor_spec(path);
  for (const auto& [k, v] : at) ase::apply_override(spec, k, v);
  return spec;
}

py::tuple periodic_files(const std::vector<std::string>& files, bool mbc, bool average,
                         bool floquet, int blades, int steps) {
  ase::PeriodicRun run{{files.begin(), files.end()}, mbc, average, floquet, blades, steps};
  ase::PeriodicRunResult r;
  {
    py::gil_scoped_release release;
    r = ase::run_periodic(run);
  }
  py::object modes = py::none();
  if (r.modes) modes = document_to_dict({"ase-periodic", {}, {*r.modes}});
  return py::make_tuple(
      std::visit([](auto&& m) -> py::object { return py::cast(std::move(m)); }, r.model), modes,
      to_list(r.warnings));
}

py::dict campbell_file(const std::string& spec, int blades, bool floquet, int steps) {
  return document_to_dict(run_interruptible("Campbell points read", [&](const Interrupt& stop) {
    ase::CampbellRun run{spec, blades, floquet, steps, [&stop](std::size_t i, std::size_t n) {
                           stop.step(static_cast<long long>(i) + 1, static_cast<long long>(n));
                         }};
    return ase::ResultDocument{"ase-periodic", {}, {ase::run_campbell(run)}};
  }));
}

py::dict trim_file(const std::string& path, const py::handle& at, int harmonics) {
  const auto overrides = named_values(at, "at");
  ase::ResultDocument doc;
  std::vector<std::string> warnings;
  bool converged = false;
  std::string message;
  {
    py::gil_scoped_release release;
    const ase::RotorSpec spec = rotor_spec(path, overrides);
    const ase::RotorTrim rt = ase::trim_rotor(spec);
    warnings = ase::airfoil_coverage_warnings(rt);
    doc = ase::trim_report(spec, rt, harmonics);
    converged = rt.trim.converged;
    message = rt.trim.message;
  }
  if (!converged) throw ase::NumericalError(message);
  py::dict out = document_to_dict(doc);
  out["warnings"] = to_list(warnings);
  return out;
}

py::dict simulate_file(const std::string& path, double duration, double output_step,
                       const py::handle& inputs, const py::handle& at, bool from_trim) {
  const auto overrides = named_values(at, "at");
  ase::RotorSimulationOptions o;
  o.duration = duration;
  o.output_step = output_step;
  o.steps = named_values(inputs, "inputs");
  o.from_trim = from_trim;
  ase::RotorSimulation sim;
  {
    py::gil_scoped_release release;
    sim = ase::simulate_rotor(rotor_spec(path, overrides), o);
  }
  py::dict out = document_to_dict({"ase-simulate", {{"model", path}}, {sim.history}});
  out["steps_accepted"] = sim.steps_accepted;
  return out;
}

py::dict beam_file(const std::string& model, const std::string& sweep,
                   std::optional<double> rotor_speed, std::optional<int> count,
                   const std::string& method, const std::string& export_path, int threads) {
  ase::StructuralRun run;
  run.model = model;
  run.sweep = sweep;
  run.rotor_speed = rotor_speed;
  run.count = count;
  run.method = method;
  run.export_path = export_path;
  run.threads = threads;
  ase::StructuralModes r;
  {
    py::gil_scoped_release release;
    r = ase::structural_modes(run);
  }
  py::dict out = document_to_dict(r.document);
  out["warnings"] = to_list(r.warnings);
  return out;
}

}  // namespace

void bind_rotor(py::module_& m) {
  m.def("_periodic_files", &periodic_files, "files"_a, "mbc"_a, "average"_a, "floquet"_a,
        "blades"_a, "steps"_a);
  m.def("_campbell_file", &campbell_file, "spec"_a, "blades"_a, "floquet"_a, "steps"_a);
  m.def("_trim_file", &trim_file, "path"_a, "at"_a, "harmonics"_a);
  m.def("_simulate_file", &simulate_file, "path"_a, "duration"_a, "output_step"_a, "inputs"_a,
        "at"_a, "from_trim"_a);
  m.def("_beam_file", &beam_file, "model"_a, "sweep"_a, "rotor_speed"_a, "count"_a, "method"_a,
        "export"_a, "threads"_a);
}

}  // namespace asepy
