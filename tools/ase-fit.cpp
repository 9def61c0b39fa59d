// ase-fit: rational s-plane approximation of a GAF table (Roger or minimum state), with the
// fit report. parse -> run_fit (aero/fit_run.hpp) -> write fit + CSVs.
#include <iostream>

#include "asekit/aero/fit_file.hpp"
#include "asekit/aero/fit_run.hpp"
#include "asekit/io/number_format.hpp"
#include "support/tool_main.hpp"

int main(int argc, char** argv) {
  using namespace ase;
  CLI::App app{
      "Rational function approximation of generalized aerodynamic forces (docs/aero.md):\n"
      "  Q(p) ~ A0 + A1 p + A2 p^2 + sum A_(i+2) p/(p + b_i)          (roger)\n"
      "  Q(p) ~ A0 + A1 p + A2 p^2 + D (pI - R)^-1 E p, R = -diag(b)  (minstate)\n"
      "p = s b / V, b the semichord of the table's k. The fit is exact at k = 0 (real part at the\n"
      "lowest k when k = 0 is not tabulated) unless --no-exact-zero. Writes the fit (YAML) and,\n"
      "on request, the per-element report (--report) and data-vs-fit curves (--curves).\n"};
  app.name("ase-fit");
  tool::setup_app(app,
                  "ase-fit models/typical_section/typical_section_gaf.yaml --lags 4 -o fit.yaml");
  std::string source, output, report, curves, method = "roger", rule = "roger";
  int num_lags = 4;
  std::vector<double> lag_roots, gust_roots, bounds;
  double exact_at = -1.0, mach = -1.0;
  bool optimize = false, no_a2 = false, no_zero = false, no_normalize = false, quiet = false;
  app.add_option("GAF_SOURCE", source, "GAF file (YAML: data, strip_theory or op4)")->required();
  app.add_option("--method", method, "roger (default) or minstate")
      ->check(CLI::IsMember({"roger", "minstate"}));
  auto* lags_opt =
      app.add_option("--lags", num_lags, "number of lag roots placed by --lag-rule (default 4)")
          ->check(CLI::Range(0, 100));
  app.add_option("--lag-roots", lag_roots, "lag roots b1,b2,... (> 0, in units of k)")
      ->delimiter(',')
      ->excludes(lags_opt);
  app.add_option("--lag-rule", rule, "roger: k_max/i (default); karpel: 1.7 k_max (i/(n+1))^2")
      ->check(CLI::IsMember({"roger", "karpel"}));
  app.add_option("--gust-lag-roots", gust_roots, "separate lag roots of the gust columns")
      ->delimiter(',');
  app.add_flag("--optimize-lags", optimize, "optimize the lag roots (NLopt BOBYQA, bounded)");
  app.add_option("--lag-bounds", bounds,
                 "lower,upper bounds of optimized lags (default 0.01 k_max, 2 k_max)")
      ->delimiter(',')
      ->expected(2);
  app.add_option("--exact-at", exact_at, "also match the data exactly at this tabulated k");
  app.add_flag("--no-a2", no_a2, "A2 = 0 (no apparent-mass term)");
  app.add_flag("--no-exact-zero", no_zero, "do not constrain the fit at k = 0");
  app.add_flag("--no-normalize", no_normalize, "do not weight elements by 1 / max |Q_ij|");
  app.add_option("--mach", mach,
                 "Mach number of the fit (interpolated between tables; required "
                 "when the source has several)");
  app.add_option("-o,--output", output, "fit file (YAML)")->required();
  app.add_option("--report", report, "per-element error CSV");
  app.add_option("--curves", curves, "data vs fit on a fine k grid, CSV");
  app.add_flag("-q,--quiet", quiet, "no summary on stdout");
  return tool::run(app, argc, argv, [&] {
    FitRun run;
    run.source = source;
    run.mach = mach;
    FitOptions& o = run.options;
    o.method = fit_method_from_string(method);
    o.num_lags = num_lags;
    o.lags = lag_roots;
    o.gust_lags = gust_roots;
    o.lag_rule = rule == "karpel" ? FitOptions::LagRule::karpel : FitOptions::LagRule::roger;
    o.exact_at_zero = !no_zero;
    o.exact_at_k = exact_at;
    o.use_a2 = !no_a2;
    o.normalize_elements = !no_normalize;
    run.optimize_lags = optimize;
    if (bounds.size() == 2) run.bounds.lower = bounds[0], run.bounds.upper = bounds[1];
    const FitRunResult r = run_fit(run);
    const RationalFit& fit = r.fit;
    const FitReport& rep = r.report;
    write_rational_fit(fit, output, {source, rep.weighted_error, rep.max_normalized_error});
    if (!report.empty()) write_fit_report_csv(rep, report);
    if (!curves.empty()) write_fit_curves_csv(r.table, fit, curves);
    std::string opt_note;
    if (r.optimization)
      opt_note = "lag optimization: J " + format_double(r.optimization->initial_error) + " -> " +
                 format_double(r.optimization->final_error) + " in " +
                 std::to_string(r.optimization->evaluations) + " fits (" + r.optimization->status +
                 ")";
    if (!quiet) {
      std::cout << output << ": " << to_string(fit.method) << " fit at Mach "
                << format_double(fit.mach) << ", " << fit.num_modes() << " modes, "
                << fit.num_columns() << " columns, " << fit.num_aero_states()
                << " aerodynamic states; lags";
      for (double b : fit.lags) std::cout << ' ' << format_double(b);
      std::cout << "\nweighted error J " << format_double(rep.weighted_error)
                << ", largest normalized element error " << format_double(rep.max_normalized_error)
                << " (" << rep.worst_element << ")\n";
      if (!opt_note.empty()) std::cout << opt_note << "\n";
    }
  });
}
