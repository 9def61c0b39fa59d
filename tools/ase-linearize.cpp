// ase-linearize: writes the linear model of a model file at an operating point. An aeroelastic
// model gives the aeroservoelastic plant at a flight condition; a rotor model is trimmed and gives
// the periodic A(psi), B(psi), Gamma(psi), C(psi), D(psi) at N azimuth stations of the trim
// orbit, with every signal tagged (frame, blade, derivative order) for ase-periodic.
#include <iostream>

#include "asekit/aeroelastic/aeroelastic_file.hpp"
#include "asekit/aeroelastic/flight_parameters.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/linearize.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/rotor/rotor_file.hpp"
#include "asekit/rotor/rotor_linearization.hpp"
#include "support/operating_overrides.hpp"
#include "support/tool_main.hpp"

int main(int argc, char** argv) {
  using namespace ase;
  CLI::App app{
      "Writes the linear model of a model file. Aeroelastic models (kind: aeroelastic) give\n"
      "the plant at a flight condition, --at V=137,rho=1.225 (or V=...,altitude=..., or\n"
      "Mach=...,altitude=...: parameters V/velocity, rho/density, altitude, Mach/mach,\n"
      "dynamic_pressure/q; docs/aeroelastic.md); rotor models (kind: rotor) are trimmed and\n"
      "give a periodic state-space model sampled at --azimuths stations."};
  app.name("ase-linearize");
  tool::setup_app(
      app, "ase-linearize models/rotor_forward_flight/rotor.yaml --azimuths 36 -o periodic.mat");
  std::string model_path, at, output, fd_steps;
  double fd_step = 0.0;
  int azimuths = 0;
  bool fd = false, direct = false, open_loop = false;
  app.add_option("MODEL", model_path, "model file")->required();
  app.add_option("--azimuths", azimuths,
                 "azimuth stations per revolution (default: the model file's); the model is "
                 "linearized at the midpoints too, and too few stations for the harmonics of "
                 "the coefficients are an error (linearize.aliasing_tolerance, docs/rotor.md)")
      ->check(CLI::Range(2, 100000));
  app.add_option("--fd-step", fd_step,
                 "relative central-difference step for every variable (default 6e-6: h = step "
                 "max(1, |value|)); implies --finite-differences")
      ->check(ase::tool::positive_number());
  app.add_option("--fd-steps", fd_steps,
                 "absolute steps of named states, inputs or disturbances, e.g. "
                 "beta_1=1e-5,theta0=1e-6 (the others keep the relative step); implies "
                 "--finite-differences");
  app.add_option("--at", at,
                 "operating point: V=137,rho=1.225 or V=137,altitude=3000 (aeroelastic) or "
                 "rotor_speed=30,advance_ratio=0.3,theta0=0.1 (rotor)");
  app.add_flag("--finite-differences", fd,
               "central finite differences instead of exact AutoDiff Jacobians");
  app.add_flag("--direct-deflection", direct,
               "aeroelastic: control surfaces take their deflection, rate and acceleration "
               "directly (the file's actuators are not used)");
  app.add_flag("--open-loop", open_loop, "aeroelastic: do not close the file's control_loops");
  app.add_option("-o,--output", output,
                 "file to write (format by extension: .mat, .yaml, .json, ...)")
      ->required();
  return tool::run(app, argc, argv, [&] {
    if (is_aeroelastic_file(model_path)) {
      // Aeroelastic plant at the flight condition of the operating-point table
      // (aeroelastic/flight_parameters.hpp, docs/aeroelastic.md).
      if (fd || fd_step > 0.0 || !fd_steps.empty())
        throw InputError(model_path +
                         ": --finite-differences, --fd-step and --fd-steps apply to rotor models; "
                         "an aeroelastic plant is assembled linear (docs/aeroelastic.md)");
      const AeroelasticSetup s = read_aeroelastic_file(model_path);
      const FlightCondition fc =
          flight_condition(s, parse_operating_point(at, "--at"), model_path + ": --at");
      PlantOptions po;
      po.actuators = !direct;
      po.loops = !open_loop;
      StateSpace plant = build_aeroelastic_plant(s, fc, po);
      plant.operating_point().set_info("source", model_path);
      write_model(plant, output);
      std::cout << "ase-linearize: " << s.name << " at V = " << fc.velocity << " "
                << s.structure.units.velocity << ", rho = " << fc.density << " "
                << s.structure.units.density << ": " << plant.num_states() << " states, "
                << plant.num_inputs() << " inputs, " << plant.num_disturbances()
                << " disturbances, " << plant.num_outputs() << " outputs -> " << output << "\n";
      return;
    }
    if (!is_rotor_file(model_path))
      throw InputError(model_path +
                       ": not a model that ase-linearize can linearize (expected a YAML file with "
                       "'kind: rotor' or 'kind: aeroelastic')");
    RotorSpec spec = read_rotor_spec(model_path);
    for (const auto& [k, v] : tool::parse_overrides(at)) apply_override(spec, k, v);
    if (azimuths > 0) spec.azimuths = azimuths;
    sample_trim_at_linearization_azimuths(spec);
    const RotorTrim rt = trim_rotor(spec);
    for (const auto& w : airfoil_coverage_warnings(rt))
      std::cerr << "ase-linearize: warning: " << w << "\n";
    if (!rt.trim.converged) throw NumericalError(model_path + ": " + rt.trim.message);
    LinearizationOptions lo;
    lo.finite_differences = fd || fd_step > 0.0 || !fd_steps.empty();
    if (fd_step > 0.0) lo.relative_step = fd_step;
    if (!fd_steps.empty()) {
      // One list of [x; u; w] names, the order of the steps vector.
      const RotorModel probe(rt.rotor);
      SignalList variables = probe.states();
      for (const SignalList* l : {&probe.inputs(), &probe.disturbances()})
        variables.insert(variables.end(), l->begin(), l->end());
      lo.steps.assign(variables.size(), 0.0);
      for (const auto& [name, h] : tool::parse_overrides(fd_steps, "--fd-steps")) {
        if (!(h > 0.0))
          throw InputError("--fd-steps: " + name + " = " + std::to_string(h) +
                           ", expected a positive step");
        lo.steps[static_cast<size_t>(require_signal(
            variables, name, "--fd-steps variable (state, input or disturbance)"))] = h;
      }
    }
    const PeriodicStateSpace lin = linearize_trimmed_rotor(spec, rt, lo);
    write_model(lin, output);
    std::cout << "ase-linearize: " << spec.name << " trimmed and linearized at " << spec.azimuths
              << " azimuths: " << lin.reference().num_states() << " states, "
              << lin.reference().num_inputs() << " inputs, " << lin.reference().num_disturbances()
              << " disturbances, " << lin.reference().num_outputs() << " outputs -> " << output
              << "\n";
  });
}
