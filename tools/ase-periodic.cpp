// ase-periodic: multi-blade coordinates, azimuth averaging, Floquet analysis and Campbell tables
// of periodic (rotor) models. parse -> read -> lib/periodic -> write the model and the mode or
// Campbell table (core/result_table.hpp) through tools/support/tool_output.hpp.
#include <iostream>
#include <variant>

#include "asekit/core/error.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/periodic/campbell_spec.hpp"
#include "asekit/periodic/fourier.hpp"
#include "asekit/periodic/mbc.hpp"
#include "asekit/periodic/mode_table.hpp"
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

// A time-invariant model (one file, parked rotor, or no rotor at all).
void run_time_invariant(const StateSpace& ss, const Options& o) {
  const double psi = ss.operating_point().get(op::azimuth).value_or(0.0);
  const double omega = ss.operating_point().get(op::rotor_speed).value_or(0.0);
  const StateSpace model = o.do_mbc ? mbc(ss, psi, omega, o.blades) : ss;
  if (!o.model_out.empty()) write_model(model, o.model_out);
  if (o.do_average || o.do_floquet)
    write_table(o, mode_table(eigen_modes(model, o.do_mbc ? "mbc-eigen" : "eigen")));
}

void run_periodic(const PeriodicStateSpace& p, const Options& o) {
  const PeriodicStateSpace model = o.do_mbc ? mbc(p, o.blades) : p;
  std::vector<ModeRow> rows;
  std::optional<StateSpace> averaged;
  if (o.do_average) {
    AverageRule rule = AverageRule::fourier;
    try {
      require_even_azimuths(model.azimuths(), "rotating-frame average");
    } catch (const InputError&) {
      if (!o.do_mbc) throw;
      rule = AverageRule::arithmetic;
      std::cerr << "ase-periodic: warning: azimuths not evenly spaced; the MBC model is averaged "
                   "arithmetically (exact only for an isotropic rotor)\n";
    }
    averaged = average(model, rule);
    for (auto& r : eigen_modes(*averaged, o.do_mbc ? "mbc-average" : "rotating-average")) rows.push_back(r);
  }
  if (o.do_floquet) {
    FloquetOptions fo;
    fo.transition.steps = o.steps;
    const FloquetResult f = floquet(model, fo);
    for (auto& r : floquet_modes(f, model.reference().states(), o.do_mbc ? "floquet-mbc" : "floquet"))
      rows.push_back(r);
  }
  if (!o.model_out.empty()) write_model(averaged ? AnyModel(*averaged) : AnyModel(model), o.model_out);
  if (o.do_average || o.do_floquet) write_table(o, mode_table(rows));
}

void run_campbell(const Options& o) {
  const bool progress = tool::progress_enabled(o.table.quiet);
  const CampbellSpec spec = read_campbell_spec(o.campbell, [&](std::size_t i, std::size_t n) {
    if (progress) std::cerr << "\rase-periodic: point " << i + 1 << "/" << n << (i + 1 == n ? "\n" : "") << std::flush;
  });
  CampbellOptions co;
  co.num_blades = o.blades;
  co.mac_threshold = spec.mac_threshold;
  co.floquet = o.do_floquet;
  co.floquet_options.transition.steps = o.steps;
  write_table(o, campbell_table(campbell(spec.points, co), spec.parameter));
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
      run_campbell(o);
      return;
    }
    if (o.files.empty()) throw InputError("no model file given (or use --campbell SPEC)");
    if (!o.do_mbc && !o.do_floquet && !o.do_average)
      throw InputError("nothing to do: give --mbc, --average and/or --floquet");
    const AnyModel any = read_models(std::vector<fs::path>(o.files.begin(), o.files.end()));
    if (const auto* p = std::get_if<PeriodicStateSpace>(&any); p && p->num_samples() > 1)
      return run_periodic(*p, o);
    run_time_invariant(as_state_space(any, o.files.front()), o);
  });
}
