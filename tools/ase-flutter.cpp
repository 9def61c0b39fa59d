// ase-flutter: V-g / V-f sweep of an aeroelastic model file by p-k on the tabulated GAFs or by
// the eigenvalue sweep of the rational state-space model (aeroelastic/flutter_run.hpp); the
// points and crossings tables through tools/support/tool_output.hpp. With a Nastran deck and
// --modes: the deck's own FLUTTER cases by p-k on doublet-lattice GAFs
// (aeroelastic/deck_flutter.hpp).
#include <filesystem>
#include <iostream>

#include "asekit/aeroelastic/deck_flutter.hpp"
#include "asekit/aeroelastic/flutter_run.hpp"
#include "asekit/core/error.hpp"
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
      "density.\n"
      "ase-flutter DECK.bdf --modes MODES runs the deck's own FLUTTER cards (PK; FLFACT "
      "densities,\n"
      "Mach numbers and velocities) on doublet-lattice GAFs at its MKAERO pairs (docs/panel.md):\n"
      "the same tables with leading columns flutter_id, mach, density.\n"};
  app.name("ase-flutter");
  tool::setup_app(app, "ase-flutter models/goland_wing/aeroelastic.yaml --sweep velocity=60:5:200");
  std::string model, sweep, method = "pk", interpolation;
  double density = -1.0;
  tool::OutputOptions out;
  app.add_option("MODEL", model,
                 "aeroelastic model file (YAML, kind: aeroelastic), or a Nastran deck with --modes")
      ->required();
  std::string at, modes, kernel = "quartic";
  app.add_option("--sweep", sweep,
                 "velocity=START:STEP:STOP (m/s), density=... (kg/m^3) or altitude=... (m, ISA); "
                 "required for a model file");
  app.add_option("--modes", modes,
                 "with a Nastran deck as MODEL: its mode shapes (.f06, .pch or .csv); runs the "
                 "deck's FLUTTER cases");
  app.add_option("--kernel", kernel, "deck: DLM kernel, quartic (default) or parabolic")
      ->check(CLI::IsMember({"quartic", "parabolic"}));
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
    if (!modes.empty()) {
      if (!sweep.empty() || !at.empty() || density > 0.0 || method != "pk" ||
          !interpolation.empty())
        throw InputError(
            "--modes runs the deck's FLUTTER cards (PK, their densities, Mach numbers "
            "and velocities): --sweep, --at, --density, --method and "
            "--interpolation do not apply");
      DeckFlutterOptions o;
      o.dlm.kernel = dlm_kernel_from_string(kernel);
      if (tool::progress_enabled(out.quiet)) o.progress = tool::progress_bar("ase-flutter", "GAFs");
      const DeckFlutter r = deck_flutter(model, modes, o);
      ResultDocument doc{"ase-flutter",
                         {{"method", "pk"},
                          {"parameter", "velocity"},
                          {"deck", model},
                          {"modes", modes},
                          {"kernel", kernel}},
                         deck_flutter_tables(r)};
      tool::write_output(out, doc, OutputFormat::csv);
      if (!out.quiet)
        for (const std::string& w : r.warnings) std::cerr << "ase-flutter: warning: " << w << "\n";
      if (!out.quiet)
        for (const DeckFlutterCase& c : r.cases)
          for (const FlutterCrossing& x : c.sweep.crossings)
            std::cerr << "ase-flutter: FLUTTER " << c.card.id << " (Mach "
                      << format_double(c.card.mach) << ", density " << format_double(c.card.density)
                      << "): " << x.kind << " at velocity " << format_double(x.value) << ", "
                      << format_double(x.frequency_hz()) << " Hz (branch " << x.branch + 1 << ")\n";
      return;
    }
    const std::string ext = std::filesystem::path(model).extension().string();
    if (ext == ".bdf" || ext == ".dat" || ext == ".nas" || ext == ".bulk")
      throw InputError(model + ": a Nastran deck needs its mode shapes: --modes MODES");
    if (kernel != "quartic") throw InputError("--kernel applies to a deck (with --modes)");
    const FlutterRunResult r = run_flutter({model, sweep, at, method, interpolation, density, {}});
    tool::write_output(out, r.document, OutputFormat::csv);
    if (!out.quiet)
      for (const FlutterCrossing& c : r.sweep.crossings)
        std::cerr << "ase-flutter: " << c.kind << " at " << c.param << " " << format_double(c.value)
                  << ", " << format_double(c.frequency_hz()) << " Hz (branch " << c.branch + 1
                  << ")\n";
  });
}
