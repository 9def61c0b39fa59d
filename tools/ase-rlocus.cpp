// ase-rlocus: root loci and eigenvalue sweeps. parse -> root_locus() (kinds/root_locus_study.hpp,
// over analysis/root_locus.hpp) or root_locus_study() -> write_output (tables branches,
// crossings, zeros). Columns and options: docs/analysis-rlocus.md.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/kinds/root_locus_study.hpp"
#include "support/tool_main.hpp"
#include "support/tool_output.hpp"

namespace {

using namespace ase;

/// "1,2,7" -> {1, 2, 7}. @throws InputError for an item that is not an integer >= 1.
std::vector<int> branch_list(const std::string& text) {
  std::vector<int> out;
  std::stringstream ss(text);
  for (std::string b; std::getline(ss, b, ',');) {
    double v = 0.0;
    if (!parse_double(b, v) || v < 1 || v != std::floor(v))
      throw InputError("--track-branches '" + text + "': '" + b +
                       "' is not a branch number (expected integers >= 1, e.g. 1,2,7)");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Root locus and eigenvalue sweep: tracks every eigenvalue branch of the closed loop (or of "
      "a\nre-linearized model) over a parameter range, refines the step where branches come "
      "close, and\nlocates crossings of the imaginary axis (summary on stderr).\n"
      "Feedback is positive: u += gain * K * y (a stabilizing loop has a negative gain).\n"
      "Operating-point sweeps re-linearize a model file: aeroelastic (--sweep V=..., rho,\n"
      "altitude, Mach, dynamic_pressure: docs/aeroelastic.md) or rotor (rotor_speed,\n"
      "advance_ratio, theta0, ...: trimmed, MBC, azimuth-averaged at each point); --at fixes\n"
      "the parameters not swept.\n"
      "Tables (docs/analysis-rlocus.md): branches (columns: the swept parameter by its name,\n"
      "e.g. gain or V, exactly as the range's decimals; point = grid | refined | crossing;\n"
      "branch, real, imag, freq_hz = |lambda|/2pi, damping = -Re/|lambda|, dominant_states),\n"
      "crossings (parameter, value, branch, freq_hz, omega, direction = to_unstable |\n"
      "to_stable, ...) and zeros (gain loci: real, imag, freq_hz, damping). CSV to -o FILE\n"
      "writes FILE, FILE_STEM.crossings.csv and FILE_STEM.zeros.csv. --study FILE.yaml runs a\n"
      "grid of sweeps in parallel: one table of crossings and least-damped eigenvalues per "
      "case.\n"};
  app.name("ase-rlocus");
  tool::setup_app(
      app, "ase-rlocus plant.yaml --sweep gain=0:-0.05:-5 --feedback 'acc2->force2' -o locus.csv");
  RootLocusRequest q;
  tool::OutputOptions out;
  std::string model, study, track_branches;
  app.add_option("PLANT", model, "plant or model file (any readable format)");
  app.add_option("--sweep", q.sweep,
                 "PARAM=START:STEP:STOP; PARAM 'gain' is the loop gain, any other name an "
                 "operating-point parameter of a re-linearizable model (V, rho, altitude, Mach)");
  app.add_flag("--log", q.logarithmic, "logarithmic spacing: STEP is the ratio between values");
  app.add_option("--feedback", q.feedback,
                 "OUTPUTS->INPUTS (unit gain), OUTPUTS->INPUTS:NUMBER, OUTPUTS->INPUTS:K.csv (K: "
                 "inputs x outputs), or controller:FILE (dynamic controller whose inputs are named "
                 "as plant outputs and outputs as plant inputs); default y->u for a SISO plant");
  app.add_option("--at", q.at,
                 "fixed operating-point values of an operating-point sweep, e.g. V=150 or "
                 "altitude=3000 (default: the model file's)");
  app.add_option(
      "--study", study,
      "run the study file (YAML: models, sweep, feedback, at grid) instead of one PLANT");
  tool::add_output_options(app, out, "the tables");
  tool::add_threads_option(app, out);
  app.add_option("--jobs", out.threads, "the same as --threads")
      ->check(ase::tool::non_negative_number());
  RootLocusOptions& o = q.options;
  app.add_option("--dominant", o.dominant,
                 "dominant states listed per eigenvalue (default 3, 0 = none)")
      ->check(CLI::Range(0, 1000));
  app.add_option("--refine-depth", o.refine_depth,
                 "at most 2^N sub-steps per step where branches come close (default 6)")
      ->check(CLI::Range(0, 20));
  app.add_option("--crossing-steps", o.crossing_steps,
                 "at most N extra evaluations to locate each crossing of the imaginary axis "
                 "(default 60; 0 = linear interpolation between the bracketing points)")
      ->check(CLI::Range(0, 1000));
  app.add_flag("--continuation", o.continuation,
               "gain sweeps: follow every branch by continuation in the gain after one "
               "decomposition of the open loop (O(n^2) per gain; the dense path where it is not "
               "safe, reported on stderr and in the metadata); grid gains only");
  app.add_option("--track", o.track,
                 "follow only the N least-damped modes (a complex pair is one mode, both members "
                 "reported) by shift-and-invert from point to point; grid values only")
      ->check(CLI::Range(1, 100000));
  app.add_option("--track-branches", track_branches,
                 "follow these branches (1-based numbers at the first value, e.g. 1,2,7) instead "
                 "of the least-damped ones");
  return tool::run(app, argc, argv, [&] {
    const bool progress = tool::progress_enabled(out.quiet);
    if (!study.empty()) {
      if (!model.empty() || !q.sweep.empty() || !q.feedback.empty() || !q.at.empty())
        throw InputError(
            "--study takes its models, sweep, feedback and 'at' from the file: "
            "give no PLANT, --sweep, --feedback or --at with it");
      const RootLocusStudyResult r = root_locus_study(study, out.threads, [&](int d, int n) {
        if (progress)
          std::cerr << "\rase-rlocus: case " << d << "/" << n << (d == n ? "\n" : "") << std::flush;
      });
      tool::write_output(out, r.document, OutputFormat::csv);
      if (!out.quiet) std::cerr << "ase-rlocus: " << r.summary() << "\n";
      tool::require_complete(r.failed, r.cases, "cases", "the error rows of the cases table");
      tool::require_complete(r.failed_points, 0, "operating points",
                             "the failed_point rows of the cases table");
      return;
    }
    if (model.empty()) throw InputError("no PLANT given (or use --study FILE.yaml)");
    if (q.sweep.empty()) throw InputError("--sweep PARAM=START:STEP:STOP is required");
    q.model = model;
    o.threads = out.threads;
    if (!track_branches.empty()) o.track_branches = branch_list(track_branches);
    if (progress)
      o.progress = [](std::size_t done, std::size_t total) {
        std::cerr << "\rase-rlocus: " << done << "/" << total << " points" << std::flush;
      };
    const RootLocusResult r = root_locus(q);
    if (progress) std::cerr << "\n";
    tool::write_output(out, r.document, OutputFormat::csv);
    if (!out.quiet) {
      std::istringstream lines(r.summary());
      for (std::string line; std::getline(lines, line);)
        std::cerr << (line.rfind("  ", 0) == 0 ? "" : "ase-rlocus: ") << line << "\n";
    }
    tool::require_complete(r.sweep.failed.size(), std::max(r.grid_points, r.sweep.failed.size()),
                           "operating points", "the table failed_points");
  });
}
