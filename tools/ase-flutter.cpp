// ase-flutter: V-g / V-f sweep of an aeroelastic model file by p-k on the tabulated GAFs or by
// the eigenvalue sweep of the rational state-space model (aeroelastic/flutter_run.hpp); the
// points and crossings tables through tools/support/tool_output.hpp.
#include <iostream>

#include "asekit/aeroelastic/flutter_run.hpp"
#include "asekit/io/number_format.hpp"
#include "support/tool_main.hpp"
#include "support/tool_output.hpp"

using namespace ase;

int main(int argc, char** argv) {
  CLI::App app{
      "Flutter sweep of an aeroelastic model (docs/aeroelastic.md): p-k on the tabulated GAFs\n"
      "(--method pk, default) or the eigenvalue sweep of the rational state-space model\n"
      "(--method ss). Columns velocity (m/s), branch, freq_hz = |s|/2pi, freq_damped_hz =\n"
      "|Im s|/2pi, damping = -Re s/|s| (> 0 stable), real, imag (s in 1/s). Crossings (flutter /\n"
      "divergence; parameter, value, branch, freq_hz, omega, direction, kind: the schema of\n"
      "ase-rlocus): JSON table `crossings`, CSV FILE_STEM.crossings.csv beside -o FILE (on\n"
      "stdout after the points, under '# crossings'). JSON metadata: method, parameter, "
      "density.\n"};
  app.name("ase-flutter");
  tool::setup_app(app, "ase-flutter models/goland_wing/aeroelastic.yaml --sweep velocity=60:5:200");
  std::string model, sweep, method = "pk", interpolation;
  double density = -1.0;
  tool::OutputOptions out;
  app.add_option("MODEL", model, "aeroelastic model file (YAML, kind: aeroelastic)")->required();
  std::string at;
  app.add_option("--sweep", sweep,
                 "velocity=START:STEP:STOP (m/s), density=... (kg/m^3) or altitude=... (m, ISA)")
      ->required();
  app.add_option("--at", at,
                 "fixed flight-condition values (docs/aeroelastic.md table: V/velocity, "
                 "rho/density, altitude, Mach/mach, dynamic_pressure/q), e.g. altitude=3000 "
                 "(ISA density) for a velocity sweep, V=150 or Mach=0.5 (V = Mach a(h)) for an "
                 "altitude sweep");
  app.add_option("--method", method, "pk (default) or ss")->check(CLI::IsMember({"pk", "ss"}));
  app.add_option("--interpolation", interpolation,
                 "p-k: interpolation of the GAF table in k, spline (default, natural cubic) or "
                 "linear");
  app.add_option("--density", density,
                 "air density (kg/m^3), the same as --at rho=...; default: the model's `density`");
  tool::add_output_options(app, out, "the points table (CSV default; JSON with the crossings)");
  return tool::run(app, argc, argv, [&] {
    const FlutterRunResult r = run_flutter({model, sweep, at, method, interpolation, density, {}});
    tool::write_output(out, r.document, OutputFormat::csv);
    if (!out.quiet)
      for (const FlutterCrossing& c : r.sweep.crossings)
        std::cerr << "ase-flutter: " << c.kind << " at " << c.param << " " << format_double(c.value)
                  << ", " << format_double(c.frequency_hz()) << " Hz (branch " << c.branch + 1
                  << ")\n";
  });
}
