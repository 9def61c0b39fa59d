// ase-modes: eigenvalues, natural frequencies, damping ratios and dominant states of a model.
// parse -> modes_document() (analysis/modes.hpp), or structural_modes()
// (structure/structural_report.hpp) for a structure model file -> write_output.
#include <iostream>

#include "asekit/analysis/modes.hpp"
#include "asekit/core/error.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/structure/beam_file.hpp"
#include "asekit/structure/structural_report.hpp"
#include "support/tool_main.hpp"
#include "support/tool_output.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Eigen-analysis of a model: eigenvalue, natural frequency (Hz), damping ratio and "
      "the states that dominate each mode (participation factors), sorted by frequency.\n"
      "Complex-conjugate pairs are listed once (positive imaginary part).\n"
      "Table modes (docs/tools.md): mode, eigenvalue, real, imag, freq_hz = |lambda|/2pi, "
      "freq_damped_hz = |Im lambda|/2pi, damping = -Re/|lambda|, dominant_states.\n"
      "A structure model file gives the table of ase-beam (docs/structure.md).\n"};
  app.name("ase-modes");
  ase::tool::setup_app(
      app, "ase-modes models/two_dof_oscillator/two_dof_oscillator.yaml --format csv -o modes.csv");
  std::vector<std::string> inputs;
  ase::tool::OutputOptions out;
  ase::ModalOptions options;
  app.add_option("IN", inputs, "model file (any readable format, see ase-export --help)")
      ->required();
  ase::tool::add_output_options(app, out, "the mode table");
  app.add_option("--dominant", options.max_dominant, "dominant states listed per mode (default 3)")
      ->check(CLI::Range(1, 1000));
  // Structure (beam) model files: the structural path of lib/structure (docs/structure.md).
  ase::StructuralRun beam_run;
  std::string export_path;
  double rotor_speed = 0;
  auto* speed_opt = app.add_option("--rotor-speed", rotor_speed,
                                   "structure models: rotor speed (rad/s) instead of the file's");
  app.add_option("--sweep", beam_run.sweep,
                 "structure models: fan plot over rotor_speed=START:STEP:STOP (rad/s)");
  app.add_option("--export", export_path,
                 "structure models: write the modal model (modes.mat, .yaml, .json, ...)");
  ase::tool::add_threads_option(app, out);  // structure models: the fan-plot sweep
  return ase::tool::run(app, argc, argv, [&] {
    if (inputs.size() == 1 && ase::is_structure_file(inputs.front())) {
      beam_run.model = inputs.front();
      beam_run.export_path = export_path;
      beam_run.threads = out.threads;
      if (*speed_opt) beam_run.rotor_speed = rotor_speed;
      auto r = ase::structural_modes(beam_run);
      r.document.tool = "ase-modes";
      ase::tool::write_output(out, r.document, ase::OutputFormat::text);
      if (!out.quiet)
        for (const auto& w : r.warnings) std::cerr << "ase-modes: warning: " << w << '\n';
      return;
    }
    if (!beam_run.sweep.empty() || !export_path.empty() || *speed_opt)
      throw ase::InputError("--sweep, --export and --rotor-speed apply to structure models only; " +
                            inputs.front() + " is not one (no top-level 'structure:' key)");
    std::vector<std::filesystem::path> paths(inputs.begin(), inputs.end());
    const std::string source =
        inputs.size() == 1 ? inputs.front()
                           : inputs.front() + " (+" + std::to_string(inputs.size() - 1) + " files)";
    const ase::StateSpace sys = ase::as_state_space(ase::read_models(paths), source);
    ase::tool::write_output(out, ase::modes_document(sys, source, options),
                            ase::OutputFormat::text);
  });
}
