// ase-tune: structured static gain plus fixed-structure dynamic elements tuned over several
// plants (control/tuning_spec.hpp: read, build, solve, report), or an LQR / LQG reference
// design (docs/control.md). The report tables go through the common output options.
#include <iostream>
#include <sstream>

#include "asekit/control/tuning_spec.hpp"
#include "asekit/core/error.hpp"
#include "asekit/io/atomic_file.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/kinds/model_kinds.hpp"
#include "support/tool_main.hpp"
#include "support/tool_output.hpp"

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(item);
  return v;
}

std::vector<double> numbers(const std::string& text, const char* opt) {
  std::vector<double> v;
  for (const auto& item : split(text)) {
    double d = 0;
    if (!ase::parse_double(item, d))
      throw ase::InputError(std::string(opt) + ": '" + item + "' is not a number");
    v.push_back(d);
  }
  return v;
}

void emit(const std::string& file, const std::string& text) {
  if (file.empty())
    std::cout << text;
  else
    ase::write_text_atomically(file, [&](std::ostream& o) { o << text; });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "ase-tune: structured output-feedback gain tuning (Ipopt / NLopt), or an LQR / LQG "
      "reference design. TUNE: report tables (plants, signals, poles, parameters, constraints) "
      "on stdout or -o; --parameters FILE: the tuned gain and elements as YAML. An infeasible "
      "constraint is named and exits 1.",
      "ase-tune"};
  ase::tool::setup_app(app,
                       "ase-tune tune.yaml --parameters result.yaml -o report.json   |   "
                       "ase-tune --lqr plant.yaml --q 1,1,1,1 --r 0.1");
  ase::tool::OutputOptions o;
  std::string file, params, lqr, lqg, qs, rs, qns, rns, ys, us;
  app.add_option("TUNE", file, "tuning file (YAML or JSON, docs/control.md)");
  ase::tool::add_output_options(app, o, "the report tables (--lqr/--lqg: the YAML design)");
  app.add_option("--parameters", params, "TUNE: write the tuned parameters as YAML to this file");
  app.add_option("--lqr", lqr, "state-space file: an LQR gain u = K x instead (no TUNE)");
  app.add_option("--q", qs, "--lqr/--lqg: diagonal state weights, comma-separated");
  app.add_option("--r", rs, "--lqr/--lqg: diagonal input weights, comma-separated");
  app.add_option("--lqg", lqg, "state-space file: an LQG controller element instead (no TUNE)");
  app.add_option("--measured", ys, "--lqg: measured outputs, comma-separated");
  app.add_option("--inputs", us, "--lqg: driven inputs, comma-separated (--r per input)");
  app.add_option("--qn", qns, "--lqg: process-noise intensities per disturbance (Qn = G diag G^T)");
  app.add_option("--rn", rns, "--lqg: sensor-noise intensities per measured output");
  return ase::tool::run(app, argc, argv, [&] {
    if (!file.empty() && (!lqr.empty() || !lqg.empty()))
      throw ase::InputError(
          "give a tuning file or --lqr/--lqg PLANT, not both (the reference designs read only "
          "the plant; use 'gain: {start: lqr}' in the tuning file for an LQR start)");
    if (!lqr.empty() && !lqg.empty()) throw ase::InputError("give --lqr or --lqg, not both");
    std::ostringstream out;
    if (!lqg.empty()) {
      ase::write_lqg_element(out, ase::read_state_space(lqg), lqg, split(ys), split(us),
                             numbers(qs, "--q"), numbers(rs, "--r"), numbers(qns, "--qn"),
                             numbers(rns, "--rn"));
      return emit(o.output, out.str());
    }
    if (!lqr.empty()) {
      const Eigen::MatrixXd K =
          ase::lqr_design(ase::read_state_space(lqr), numbers(qs, "--q"), numbers(rs, "--r"));
      out << "# LQR gain u = K x (inputs x states of " << lqr << ")\nparameters:\n  K: [";
      for (Eigen::Index i = 0; i < K.rows(); ++i) {
        out << (i ? ", [" : "[");
        for (Eigen::Index j = 0; j < K.cols(); ++j)
          out << (j ? ", " : "") << ase::format_double(K(i, j));
        out << "]";
      }
      out << "]\nstatus: ok\n";
      return emit(o.output, out.str());
    }
    if (file.empty()) throw ase::InputError("give a tuning file or --lqr/--lqg PLANT");
    const auto study =
        ase::build_tuning_study(ase::read_tuning_spec(file), ase::open_relinearizable);
    auto opts = study.solver;
    if (ase::tool::progress_enabled(o.quiet))
      opts.progress = [](int it, double f) {
        std::cerr << "\riteration " << it << "  objective " << f << "   " << std::flush;
      };
    const auto r = ase::solve(study.problem, opts);
    if (opts.progress) std::cerr << "\n";
    if (!o.quiet) {  // the summary the text tables leave out (JSON has it as metadata)
      for (const auto& v : r.start_violations)
        std::cerr << "note: constraint infeasible at the start: " << v << "\n";
      std::cerr << "status: " << r.status << " (" << r.evaluations << " evaluations, "
                << r.gradient_evaluations << " with gradient)\n";
    }
    if (!params.empty()) {
      ase::write_tuned_parameters(out, study, r);
      emit(params, out.str());
    }
    ase::write_tuning_files(study, r);
    ase::tool::write_output(o, ase::tuning_report(study, &r), ase::OutputFormat::text);
    if (r.infeasible)
      ase::tool::fail_keeping_outputs("tuning " + r.status +
                                      "; relax the constraint or change the controller structure");
    else if (!r.success)
      ase::tool::fail_keeping_outputs(
          "optimizer failed: " + r.status + "; best point (objective " +
          ase::format_double(r.objective) + ") written with its status" +
          (r.violated_constraint.empty() ? std::string()
                                         : "; constraint '" + r.violated_constraint + "' is " +
                                               ase::format_double(r.violation) + " > 0 there"));
  });
}
