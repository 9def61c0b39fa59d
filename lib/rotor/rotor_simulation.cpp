#include "asekit/rotor/rotor_simulation.hpp"

#include <cmath>

#include "asekit/core/error.hpp"
#include "asekit/core/ode.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

namespace {
std::string signal_names(const SignalList& list) {
  std::string out;
  for (const auto& s : list) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}
}  // namespace

RotorSimulation simulate_rotor(const RotorSpec& spec, const RotorSimulationOptions& o) {
  if (!(o.duration > 0.0) || !std::isfinite(o.duration))
    throw InputError("simulation time: found " + format_double(o.duration) +
                     ", expected a finite time > 0 s");
  if (!(o.output_step >= 0.0) || !std::isfinite(o.output_step))
    throw InputError("output step: found " + format_double(o.output_step) +
                     ", expected a finite interval > 0 s (0: 1/72 revolution)");
  RotorParameters params = spec.rotor;
  Vector x0 = Vector::Zero(RotorModel(params).num_states()), u = spec.controls;
  if (o.from_trim) {
    const RotorTrim rt = trim_rotor(spec);
    if (!rt.trim.converged) throw NumericalError("trim: " + rt.trim.message);
    params = rt.rotor;
    x0 = rt.trim.x0;
    u = rt.trim.u;
  }
  const RotorModel model(params);
  Vector w = Vector::Zero(model.num_disturbances());
  for (const auto& [name, value] : o.steps) {
    if (const int i = find_signal(model.inputs(), name); i >= 0)
      u(i) += value;
    else if (const int j = find_signal(model.disturbances(), name); j >= 0)
      w(j) += value;
    else
      throw SignalError("step '" + name + "' is neither an input nor a disturbance (inputs " +
                        signal_names(model.inputs()) + "; disturbances " +
                        signal_names(model.disturbances()) + ")");
  }
  const double dt = o.output_step > 0.0 ? o.output_step : model.period() / 72.0;
  std::vector<double> times;
  for (long k = 0; static_cast<double>(k) * dt <= o.duration * (1 + 1e-12); ++k)
    times.push_back(static_cast<double>(k) * dt);
  const OdeRhs f = [&](double t, const Vector& x) {
    Vector xd;
    model.evaluate(t, x, u, w, &xd, nullptr);
    return xd;
  };
  const OdeSolution sol = integrate_adaptive(f, 0.0, x0, times);
  RotorSimulation r;
  r.steps_accepted = static_cast<int>(sol.steps_accepted);
  std::vector<TableColumn> cols{{"time", "s"}};
  for (const auto& s : model.states()) cols.push_back({s.name, s.unit});
  for (const auto& s : model.outputs()) cols.push_back({s.name, s.unit});
  r.history = ResultTable("history", std::move(cols));
  Vector y;
  for (std::size_t k = 0; k < sol.times.size(); ++k) {
    model.evaluate(sol.times[k], sol.states[k], u, w, nullptr, &y);
    std::vector<TableCell> row{sol.times[k]};
    for (Eigen::Index i = 0; i < sol.states[k].size(); ++i) row.emplace_back(sol.states[k](i));
    for (Eigen::Index i = 0; i < y.size(); ++i) row.emplace_back(y(i));
    r.history.add_row(std::move(row));
  }
  return r;
}

}  // namespace ase
