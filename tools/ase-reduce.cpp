// ase-reduce: model reduction (modal truncation, residualization, balanced truncation, SPA) of a
// plant, keeping its named inputs, disturbances and outputs; with --common-basis several plants
// in one state basis. parse -> run_reduction() (reduce/reduction_run.hpp) -> the reduced models
// (-o) and the report tables (summary, hsv, modes) through write_output. docs/reduce.md "Tool".
#include <iostream>

#include "asekit/io/result_writer.hpp"
#include "asekit/reduce/reduction_run.hpp"
#include "support/tool_main.hpp"
#include "support/tool_output.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Model reduction keeping the named inputs, disturbances and outputs.\n"
      "  balanced / spa: balanced truncation or singular perturbation approximation of the part "
      "with Re(lambda) < alpha (SLICOT AB09MD/AB09ND); poles right of alpha (unstable, rigid-body) "
      "are kept exactly. Error bound ||G-Gr||_inf <= 2 sum(discarded HSV); spa keeps the DC gain. "
      "balanced with --band F0,F1: frequency-limited Gramians (Gawronski-Juang) of that band; no "
      "a-priori bound.\n"
      "  modal: keep modes by count (--order, lowest frequency first), --band, --max-damping or "
      "--modes (dominant state names); aerodynamic (first-order) modes kept unless --aero "
      "discard.\n"
      "  residualize: as modal, but discarded modes contribute statically (DC gain exact); with "
      "--states: singular perturbation of those states; with --dofs on a second-order model: "
      "quasi-static reduction (CAMRAD QSTRAN).\n"
      "  --common-basis: balanced truncation of several PLANTs (operating points, same states and "
      "signals) in one state basis from their summed Gramians; one -o per PLANT.\n"
      "Report tables (docs/reduce.md): summary (one row per plant: method, original_order, order, "
      "num_unstable, alpha, bound, error_hinf, error_peak_rad_s, ...), hsv (index, hsv, kept) and "
      "modes (modal methods: mode, kept, class, real, imag, freq_hz, damping, dominant_states), "
      "on stdout or to --report FILE.\n"};
  app.name("ase-reduce");
  ase::tool::setup_app(
      app, "ase-reduce plant.yaml --method balanced --order 20 -o plant_r20.yaml --format json");
  ase::ReductionRequest q;
  ase::tool::OutputOptions out;
  std::vector<std::string> plants, outputs;
  std::string freq_csv;
  app.add_option("PLANT", plants, "model file (any readable format); several with --common-basis")
      ->required();
  app.add_option("-o,--output", outputs,
                 "reduced model file (format from the extension); one per PLANT, in order")
      ->required()
      ->allow_extra_args(false);  // -o A -o B; never swallows a following PLANT
  app.add_option("--report", out.output,
                 "write the report tables to this file instead of stdout (format from --format or "
                 "the extension; CSV: FILE and FILE_STEM.TABLE.csv)");
  app.add_option("--format", out.format, "report format: table (default), csv or json")
      ->check(CLI::IsMember({"table", "text", "csv", "json"}));
  app.add_flag("-q,--quiet", out.quiet, "no progress messages or warnings on stderr");
  app.add_flag("--common-basis", q.common_basis,
               "balanced truncation of every PLANT in one state basis (summed Gramians), so the "
               "reduced models can be interpolated or scheduled");
  app.add_option("--method", q.method, "modal, residualize, balanced (default) or spa")
      ->check(CLI::IsMember({"modal", "residualize", "balanced", "spa"}));
  auto* order =
      app.add_option("--order", q.order,
                     "reduced order (balanced/spa: states; modal: number of structural modes)");
  app.add_option("--tol", q.tolerance, "balanced/spa: keep states with Hankel singular value > TOL")
      ->excludes(order);
  app.add_option("--alpha", q.alpha,
                 "stability boundary (<= 0, 1/s): poles with Re >= alpha are "
                 "kept exactly; default -100 sqrt(eps ||A||_1)");
  app.add_option("--variant", q.variant, "balancing-free (default) or square-root")
      ->check(CLI::IsMember({"balancing-free", "square-root"}));
  app.add_flag("--equilibrate", q.equilibrate, "scale (A,B,C) before balancing (SLICOT TB01ID)");
  app.add_option("--band", q.band_hz,
                 "modal: keep structural modes with F0 <= freq <= F1 (Hz); balanced: balance the "
                 "frequency-limited Gramians of the band F0..F1 Hz (F1 may be inf)")
      ->expected(2)
      ->delimiter(',');
  app.add_option("--max-damping", q.max_damping, "modal: keep structural modes with damping <= Z");
  app.add_option("--modes", q.modes, "modal: keep modes whose dominant states match (names/globs)");
  app.add_option("--aero", q.aero, "modal: keep (default) or discard aerodynamic modes")
      ->check(CLI::IsMember({"keep", "discard"}));
  app.add_option("--states", q.states, "residualize: states to residualize (names/globs)");
  app.add_option("--dofs", q.dofs, "residualize a second-order model: quasi-static DOFs");
  app.add_option("--inputs", q.inputs, "control inputs to keep (names/globs; default all)");
  app.add_option("--outputs", q.outputs_kept, "outputs to keep (names/globs; default all)");
  app.add_option("--disturbances", q.disturbances,
                 "disturbances to keep (names/globs; default all)");
  app.add_option("--freq-csv", freq_csv, "write sigma_max of G, Gr and G-Gr on a log grid (CSV)");
  app.add_option("--freq-range", q.frequency_range_hz,
                 "F0,F1 in Hz for --freq-csv (default 0.01,100)")
      ->expected(2)
      ->delimiter(',');
  app.add_option("--freq-points", q.frequency_points, "points of --freq-csv (default 200)")
      ->check(CLI::Range(2, 100000));
  bool no_error = false;
  app.add_flag("--no-error", no_error,
               "skip the H-infinity error (AB13DD, O(n^3) per iteration: for 1000 states it costs "
               "much more than the reduction)");
  return ase::tool::run(app, argc, argv, [&] {
    q.plants.assign(plants.begin(), plants.end());
    q.outputs.assign(outputs.begin(), outputs.end());
    q.compute_error = !no_error;
    q.frequency_response = !freq_csv.empty();
    if (ase::tool::progress_enabled(out.quiet))
      q.progress = [](const std::string& s) { std::cerr << "ase-reduce: " << s << "\n"; };
    const ase::ReductionRun r = ase::run_reduction(q);
    if (r.frequency_table) {
      ase::ResultDocument fr{"ase-reduce", {}, {*r.frequency_table}};
      ase::write_result(freq_csv, fr, ase::OutputFormat::csv, std::cout);
    }
    ase::tool::write_output(out, r.document, ase::OutputFormat::text);
    if (!out.quiet)
      for (const auto& w : r.warnings) std::cerr << "ase-reduce: warning: " << w << "\n";
  });
}
