// ase-periodic: multi-blade coordinates, azimuth averaging, Floquet analysis and Campbell tables
// of periodic (rotor) models. parse -> periodic/periodic_run.hpp -> write the model and the mode or
// Campbell table (core/result_table.hpp) through tools/support/tool_output.hpp.
#include <iostream>

#include "asekit/io/model_file.hpp"
#include "asekit/periodic/periodic_run.hpp"
#include "support/tool_main.hpp"
#include "support/tool_output.hpp"

namespace {

using namespace ase;
namespace fs = std::filesystem;

struct Options {
  std::vector<std::string> files;
  bool do_mbc = false, do_floquet = false, do_average = false;
  int blades = 0, steps = 360;
  std::string model_out, campbell;
  tool::OutputOptions table;  ///< the mode or Campbell table (--modes, or -o with --campbell)
};

void write_table(const Options& o, ResultTable t) {
  tool::write_output(o.table, {"ase-periodic", {}, {std::move(t)}}, OutputFormat::csv);
}

void run_files(const Options& o) {
  const PeriodicRunResult r =
      run_periodic({std::vector<fs::path>(o.files.begin(), o.files.end()), o.do_mbc, o.do_average,
                    o.do_floquet, o.blades, o.steps});
  for (const auto& w : r.warnings) std::cerr << "ase-periodic: warning: " << w << "\n";
  if (!o.model_out.empty()) write_model(r.model, o.model_out);
  if (r.modes) write_table(o, *r.modes);
}

void run_campbell_spec(const Options& o) {
  const bool progress = tool::progress_enabled(o.table.quiet);
  CampbellRun run{o.campbell, o.blades, o.do_floquet, o.steps, {}};
  if (progress)
    run.progress = [](std::size_t i, std::size_t n) {
      std::cerr << "\rase-periodic: point " << i + 1 << "/" << n << (i + 1 == n ? "\n" : "")
                << std::flush;
    };
  write_table(o, run_campbell(run));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Multi-blade coordinates (any number of blades), azimuth averaging, Floquet analysis "
               "and Campbell tables of periodic rotor models (docs/periodic.md). Mode table columns: "
               "mode, freq_hz, damping, method, dominant_dofs, real, imag."};
  app.name("ase-periodic");
  tool::setup_app(app, "ase-periodic ws03.0.1.lin ws03.0.13.lin ws03.0.34.lin --mbc --average -o mbc.yaml --modes modes.csv");
  Options o;
  app.add_option("files", o.files, "A periodic model file, or the OpenFAST .lin files of one operating point");
  app.add_flag("--mbc", o.do_mbc, "Apply the multi-blade coordinate transformation (rotating signals need blade tags)");
  app.add_flag("--floquet", o.do_floquet, "Floquet analysis (periodic Schur of the transition-matrix product)");
  app.add_flag("--average", o.do_average, "Constant-coefficient approximation: average over azimuth (in the MBC frame with --mbc, else in the rotating frame)");
  app.add_option("--blades", o.blades, "Number of blades (default: the largest blade index of the signals)")->check(ase::tool::positive_number());
  app.add_option("--steps", o.steps, "Azimuth steps of the Floquet analysis")->check(ase::tool::positive_number());
  app.add_option("--format", o.table.format, "table, csv or json: the mode or Campbell table (default: from the extension of its file, else csv)")
      ->check(CLI::IsMember({"table", "csv", "json"}));
  app.add_option("-o,--output", o.model_out, "Output model (format by extension; averaged with --average, else periodic); with --campbell the table");
  app.add_option("--modes", o.table.output, "Mode table file (default: standard output)");
  app.add_option("--campbell", o.campbell, "Campbell table from a YAML spec of operating points (docs/periodic.md)");
  app.add_flag("-q,--quiet", o.table.quiet, "No progress output");
  return tool::run(app, argc, argv, [&] {
    if (!o.campbell.empty()) {
      if (!o.model_out.empty()) o.table.output = o.model_out;
      run_campbell_spec(o);
      return;
    }
    run_files(o);
  });
}
