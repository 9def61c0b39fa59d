#include "asekit/rotor/rotor_linearization.hpp"

#include <numbers>

#include "asekit/core/error.hpp"
#include "asekit/periodic/sampling_check.hpp"

namespace ase {

void sample_trim_at_linearization_azimuths(RotorSpec& spec) {
  const int n = 2 * spec.azimuths;  // stations and midpoints
  TrimOptions& o = spec.trim_options;
  if (o.steps_per_rev % n != 0) o.steps_per_rev = n * ((o.steps_per_rev + n - 1) / n);
  o.azimuth_stations = n;
}

void add_trim_to_operating_point(OperatingPoint& op, const RotorModel& model, const RotorTrim& rt) {
  // Inputs at trim (OpenFAST's u_op): collective and cyclic pitch, individual pitches, torque.
  const SignalList& inputs = model.inputs();
  for (size_t i = 0; i < inputs.size() && static_cast<Eigen::Index>(i) < rt.trim.u.size(); ++i)
    op.set("trim_" + inputs[i].name, rt.trim.u(static_cast<Eigen::Index>(i)), inputs[i].unit);
  // Period averages of the first-order states (the dynamic-inflow states lambda_0, lambda_1c,
  // lambda_1s with Pitt-Peters) over the stations of the orbit (OpenFAST's x_op, averaged).
  const SignalList& states = model.states();
  const size_t stations = rt.trim.orbit.size() / 2;
  for (size_t j = 0; j < states.size() && stations > 0; ++j) {
    if (states[j].derivative_order != 1 || states[j].frame != Frame::fixed) continue;
    double sum = 0.0;
    for (size_t k = 0; k < rt.trim.orbit.size(); k += 2)
      sum += rt.trim.orbit[k](static_cast<Eigen::Index>(j));
    op.set("trim_" + states[j].name, sum / static_cast<double>(stations), states[j].unit);
  }
  if (!rt.trim.history.empty()) {
    op.set("trim_target_residual", rt.trim.history.back().target_residual, "");
    op.set("trim_periodicity_residual", rt.trim.history.back().periodicity_residual, "");
  }
  std::string variables;
  for (const std::string& v : rt.trim.variables) variables += (variables.empty() ? "" : ",") + v;
  op.set_info("trim_variables", variables);
  op.set_info("trim", rt.trim.converged ? "converged" : "not converged: " + rt.trim.message);
}

PeriodicStateSpace linearize_trimmed_rotor(const RotorSpec& spec, const RotorTrim& rt,
                                           const LinearizationOptions& options) {
  const size_t n = static_cast<size_t>(spec.azimuths);
  if (rt.trim.orbit.size() != 2 * n)
    throw InputError(spec.source.string() + ": the trim orbit has " +
                     std::to_string(rt.trim.orbit.size()) + " samples, expected " +
                     std::to_string(2 * n) +
                     " (stations and midpoints: sample_trim_at_linearization_azimuths)");
  const RotorModel model(rt.rotor);
  const Vector w = Vector::Zero(static_cast<Eigen::Index>(model.disturbances().size()));
  const double T = model.period(), two_pi = 2.0 * std::numbers::pi;
  std::vector<StateSpace> at_stations, at_midpoints;
  std::vector<double> psi_stations, psi_midpoints;
  for (size_t k = 0; k < 2 * n; ++k) {
    const double psi = two_pi * static_cast<double>(k) / static_cast<double>(2 * n);
    StateSpace s = linearize(model, psi / two_pi * T, rt.trim.orbit[k], rt.trim.u, w, options);
    add_trim_to_operating_point(s.operating_point(), model, rt);
    (k % 2 == 0 ? at_stations : at_midpoints).push_back(std::move(s));
    (k % 2 == 0 ? psi_stations : psi_midpoints).push_back(psi);
  }
  const double omega = two_pi / T;
  PeriodicStateSpace stations(std::move(at_stations), std::move(psi_stations), omega);
  const PeriodicStateSpace midpoints(std::move(at_midpoints), std::move(psi_midpoints), omega);
  require_resolved_harmonics(stations, midpoints, spec.aliasing_tolerance, spec.source.string());
  return stations;
}

}  // namespace ase
