// ase-trim: trims a rotor model (periodic trim of the controls to period-averaged targets) and
// prints the trim variables, targets and the harmonics of the periodic response; or trims a
// free-flight model (docs/free-flight.md) and prints controls, attitudes and rotor loads.
#include <iostream>

#include "asekit/core/error.hpp"
#include "asekit/flight/free_flight_file.hpp"
#include "asekit/rotor/trim_report.hpp"
#include "support/operating_overrides.hpp"
#include "support/tool_main.hpp"
#include "support/tool_output.hpp"

int main(int argc, char** argv) {
  using namespace ase;
  CLI::App app{
      "Trims a rotor model: finds the periodic orbit and the trim variables (controls, and\n"
      "the shaft angle for a propulsive trim) that meet the period-averaged targets of the\n"
      "model file (docs/rotor.md, \"Trim variables and targets\"). A free-flight model\n"
      "(kind: free_flight) is trimmed to force and moment equilibrium in its flight condition\n"
      "(docs/free-flight.md)."};
  app.name("ase-trim");
  tool::setup_app(app, "ase-trim models/rotor_forward_flight/rotor.yaml --format json");
  std::string model_path, at;
  tool::OutputOptions out;
  int harmonics_count = 2;
  bool derivatives = false;
  app.add_option("MODEL", model_path, "rotor or free-flight model file (kind: rotor, free_flight)")
      ->required();
  app.add_option("--at", at,
                 "operating-point overrides, e.g. rotor_speed=30,advance_ratio=0.2 (rotor) or "
                 "speed=40,flight_path_angle=0.05,turn_rate=0.1 (free flight)");
  app.add_flag("--derivatives", derivatives,
               "free flight: add the stability and control derivatives table");
  app.add_option("--harmonics", harmonics_count, "harmonics of each displacement state to report")
      ->check(CLI::Range(0, 20));
  tool::add_output_options(app, out, "the report (tables of rotor/trim_report.hpp)");
  return tool::run(app, argc, argv, [&] {
    if (is_free_flight_file(model_path)) {
      FreeFlightSpec ff = read_free_flight_spec(model_path);
      for (const auto& [k, v] : tool::parse_overrides(at)) apply_free_flight_override(ff, k, v);
      const FreeFlightModel model(ff.vehicle);
      const FlightTrim t = trim_free_flight(model, ff.trim);
      StabilityDerivatives d;
      if (derivatives && t.converged) d = stability_derivatives(model, t);
      tool::write_output(
          out, free_flight_trim_report(ff, model, t, derivatives && t.converged ? &d : nullptr),
          OutputFormat::text);
      if (!t.converged) tool::fail_keeping_outputs(t.message);
      return;
    }
    RotorSpec spec = read_rotor_spec(model_path);
    for (const auto& [k, v] : tool::parse_overrides(at)) apply_override(spec, k, v);
    const RotorTrim rt = trim_rotor(spec);
    if (!out.quiet)
      for (const auto& w : airfoil_coverage_warnings(rt))
        std::cerr << "ase-trim: warning: " << w << "\n";
    tool::write_output(out, trim_report(spec, rt, harmonics_count), OutputFormat::text);
    if (!rt.trim.converged) tool::fail_keeping_outputs(rt.trim.message);
  });
}
