// ase-linearize: writes the linear model of a model file at an operating point. An aeroelastic
// model gives the aeroservoelastic plant at a flight condition; a rotor model is trimmed and gives
// the periodic A(psi), B(psi), Gamma(psi), C(psi), D(psi) at N azimuth stations of the trim
// orbit, with every signal tagged (frame, blade, derivative order) for ase-periodic.
#include <iostream>

#include "asekit/kinds/model_linearization.hpp"
#include "support/tool_main.hpp"
#include "support/tool_output.hpp"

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
                 "rotor_speed=30,advance_ratio=0.3,theta0=0.1 (rotor) or "
                 "speed=40,flight_path_angle=0.05 (free flight: the 6-DOF flight-dynamics "
                 "model about the trim, docs/free-flight.md)");
  app.add_flag("--finite-differences", fd,
               "central finite differences instead of exact AutoDiff Jacobians");
  app.add_flag("--direct-deflection", direct,
               "aeroelastic: control surfaces take their deflection, rate and acceleration "
               "directly (the file's actuators are not used)");
  app.add_flag("--open-loop", open_loop, "aeroelastic: do not close the file's control_loops");
  app.add_option("-o,--output", output,
                 "file to write (format by extension: .mat, .yaml, .json, ...)")
      ->required();
  bool quiet = false;
  tool::add_quiet_option(app, quiet);
  return tool::run(app, argc, argv, [&] {
    ModelLinearizationOptions o;
    o.at = at;
    o.azimuths = azimuths;
    o.finite_differences = fd;
    o.relative_step = fd_step;
    o.steps = fd_steps;
    o.direct_deflection = direct;
    o.open_loop = open_loop;
    const ModelLinearization r = linearize_model_file(model_path, o);
    for (const auto& w : r.warnings) std::cerr << "ase-linearize: warning: " << w << "\n";
    write_model(r.model, output);
    std::cout << "ase-linearize: " << r.summary << " -> " << output << "\n";
  });
}
