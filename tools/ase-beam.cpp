// ase-beam: natural modes and fan plots of structure (beam) model files.
// parse -> ase::structural_modes() (structure/structural_report.hpp) -> write_output;
// optional modal export. The same library call serves `ase-modes MODEL.yaml` for structure
// models. Columns: docs/structure.md "Tool".
#include <iostream>

#include "asekit/structure/structural_report.hpp"
#include "support/tool_main.hpp"
#include "support/tool_output.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Natural frequencies, mode types (flap, lag, torsion, axial, coupled) and "
      "participation of a structure model; --sweep gives a fan (Campbell) plot with "
      "modes tracked by MAC.\nTable modes (docs/structure.md): rotor_speed (rad/s), "
      "mode, freq_hz, freq_rad_s, damping, type, mac and, at one speed, part_axial, "
      "part_lag, part_flap, part_torsion (fractions)."};
  app.name("ase-beam");
  ase::tool::setup_app(app,
                       "ase-beam models/uniform_blade/uniform_blade.yaml --sweep "
                       "rotor_speed=0:2:50 --format csv -o fan.csv");
  ase::StructuralRun run;
  ase::tool::OutputOptions out;
  std::string model, exported;
  double speed = 0;
  int count = 0;
  app.add_option("MODEL", model, "structure model file (YAML with a 'structure:' block)")
      ->required();
  app.add_option("--sweep", run.sweep, "rotor_speed=START:STEP:STOP (rad/s): fan plot");
  auto* sp = app.add_option("--rotor-speed", speed, "rotor speed (rad/s) instead of the file's");
  auto* cn =
      app.add_option("--count", count, "number of modes / branches (default: file's modes.count)");
  app.add_option("--method", run.method, "auto (default: dense up to 2000 DOFs), dense or sparse");
  app.add_option("--export", exported, "write the modal model (modes.mat, .yaml, .json, ...)");
  ase::tool::add_output_options(app, out, "the mode table");
  ase::tool::add_threads_option(app, out);
  return ase::tool::run(app, argc, argv, [&] {
    run.model = model;
    if (*sp) run.rotor_speed = speed;
    if (*cn) run.count = count;
    run.export_path = exported;
    run.threads = out.threads;
    const auto r = ase::structural_modes(run);
    ase::tool::write_output(out, r.document, ase::OutputFormat::text);
    if (!out.quiet)
      for (const auto& w : r.warnings) std::cerr << "ase-beam: warning: " << w << '\n';
  });
}
