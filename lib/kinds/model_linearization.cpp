#include "asekit/kinds/model_linearization.hpp"

#include <sstream>

#include "asekit/aeroelastic/aeroelastic_file.hpp"
#include "asekit/aeroelastic/flight_parameters.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/linearize.hpp"
#include "asekit/flight/free_flight_file.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/rotor/rotor_file.hpp"
#include "asekit/rotor/rotor_linearization.hpp"

namespace ase {

namespace {

ModelLinearization aeroelastic(const std::filesystem::path& path,
                               const ModelLinearizationOptions& o) {
  if (o.finite_differences || o.relative_step > 0.0 || !o.steps.empty() || o.azimuths > 0)
    throw InputError(path.string() +
                     ": finite differences, their steps and azimuths apply to rotor models; an "
                     "aeroelastic plant is assembled linear (docs/aeroelastic.md)");
  const AeroelasticSetup s = read_aeroelastic_file(path);
  const FlightCondition fc =
      flight_condition(s, parse_operating_point(o.at, "--at"), path.string() + ": --at");
  PlantOptions po;
  po.actuators = !o.direct_deflection;
  po.loops = !o.open_loop;
  StateSpace plant = build_aeroelastic_plant(s, fc, po);
  plant.operating_point().set_info("source", path.string());
  std::ostringstream m;
  m << s.name << " at V = " << format_double(fc.velocity) << " " << s.structure.units.velocity
    << ", rho = " << format_double(fc.density) << " " << s.structure.units.density << ": "
    << plant.num_states() << " states, " << plant.num_inputs() << " inputs, "
    << plant.num_disturbances() << " disturbances, " << plant.num_outputs() << " outputs";
  return {AnyModel(std::move(plant)), {}, m.str()};
}

ModelLinearization rotor(const std::filesystem::path& path, const ModelLinearizationOptions& o) {
  RotorSpec spec = read_rotor_spec(path);
  for (const OperatingParameter& p : parse_operating_point(o.at, "--at").parameters)
    apply_override(spec, p.name, p.value);
  if (o.azimuths > 0) spec.azimuths = o.azimuths;
  sample_trim_at_linearization_azimuths(spec);
  const RotorTrim rt = trim_rotor(spec);
  ModelLinearization r;
  r.warnings = airfoil_coverage_warnings(rt);
  if (!rt.trim.converged) throw NumericalError(path.string() + ": " + rt.trim.message);
  LinearizationOptions lo;
  lo.finite_differences = o.finite_differences || o.relative_step > 0.0 || !o.steps.empty();
  if (o.relative_step > 0.0) lo.relative_step = o.relative_step;
  if (!o.steps.empty()) {
    // One list of [x; u; w] names, the order of the steps vector.
    const RotorModel probe(rt.rotor);
    SignalList variables = probe.states();
    for (const SignalList* l : {&probe.inputs(), &probe.disturbances()})
      variables.insert(variables.end(), l->begin(), l->end());
    lo.steps.assign(variables.size(), 0.0);
    for (const OperatingParameter& p : parse_operating_point(o.steps, "--fd-steps").parameters) {
      if (!(p.value > 0.0))
        throw InputError("--fd-steps: " + p.name + " = " + format_double(p.value) +
                         ", expected a positive step");
      lo.steps[static_cast<std::size_t>(require_signal(
          variables, p.name, "--fd-steps variable (state, input or disturbance)"))] = p.value;
    }
  }
  PeriodicStateSpace lin = linearize_trimmed_rotor(spec, rt, lo);
  std::ostringstream m;
  m << spec.name << " trimmed and linearized at " << spec.azimuths
    << " azimuths: " << lin.reference().num_states() << " states, " << lin.reference().num_inputs()
    << " inputs, " << lin.reference().num_disturbances() << " disturbances, "
    << lin.reference().num_outputs() << " outputs";
  r.model = AnyModel(std::move(lin));
  r.summary = m.str();
  return r;
}

// The 6-DOF flight-dynamics model about the free-flight trim (flight/flight_dynamics.hpp).
ModelLinearization free_flight(const std::filesystem::path& path,
                               const ModelLinearizationOptions& o) {
  if (o.finite_differences || o.relative_step > 0.0 || !o.steps.empty() || o.azimuths > 0 ||
      o.direct_deflection || o.open_loop)
    throw InputError(path.string() +
                     ": finite-difference options, azimuths, direct deflection and open loop do "
                     "not apply to a free-flight model (its derivatives are central differences "
                     "of converged rotor solutions, docs/free-flight.md)");
  FreeFlightSpec spec = read_free_flight_spec(path);
  for (const OperatingParameter& p : parse_operating_point(o.at, "--at").parameters)
    apply_free_flight_override(spec, p.name, p.value);
  const FreeFlightModel model(spec.vehicle);
  const FlightTrim trim = trim_free_flight(model, spec.trim);
  if (!trim.converged) throw NumericalError(path.string() + ": " + trim.message);
  StateSpace ss = flight_dynamics_model(model, trim, stability_derivatives(model, trim));
  ss.operating_point().set_info("source", path.string());
  std::ostringstream m;
  m << spec.name << " trimmed at V = " << format_double(trim.condition.speed)
    << " m/s, gamma = " << format_double(trim.condition.flight_path_angle)
    << " rad: 6-DOF flight-dynamics model, " << ss.num_states() << " states, " << ss.num_inputs()
    << " pilot controls";
  return {AnyModel(std::move(ss)), {}, m.str()};
}

}  // namespace

ModelLinearization linearize_model_file(const std::filesystem::path& path,
                                        const ModelLinearizationOptions& options) {
  if (is_aeroelastic_file(path)) return aeroelastic(path, options);
  if (is_free_flight_file(path)) return free_flight(path, options);
  if (!is_rotor_file(path))
    throw InputError(path.string() +
                     ": not a model that can be linearized (expected a YAML file with "
                     "'kind: rotor', 'kind: aeroelastic' or 'kind: free_flight')");
  if (options.direct_deflection || options.open_loop)
    throw InputError(path.string() +
                     ": direct deflection and open loop apply to aeroelastic models");
  return rotor(path, options);
}

}  // namespace ase
