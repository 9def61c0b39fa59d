// ase-gust: response of a plant to atmospheric turbulence (continuous: RMS, A-bar, N0,
// covariance; discrete: 1-cos gusts, peaks and critical gradient) and scripted gust studies.
// parse -> kinds/gust_run.hpp (run_gust, run_gust_study_file) -> tool_output (docs/gust.md).
#include <iostream>

#include "asekit/core/error.hpp"
#include "asekit/kinds/gust_run.hpp"
#include "support/tool_main.hpp"
#include "support/tool_output.hpp"

namespace {

using namespace ase;

// A table of the document written to its own file (--psd, --covariance, --histories).
void write_table(const ResultDocument& doc, const std::string& name, const std::string& path) {
  for (const auto& t : doc.tables)
    if (t.name == name)
      write_result(path, ResultDocument{doc.tool, {}, {t}}, OutputFormat::csv, std::cout);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Response of a linear plant to atmospheric turbulence (docs/gust.md).\n"
      "Continuous (default): RMS, A-bar = rms/sigma, N0 (Rice, Hz), covariance and correlation "
      "of the outputs, by an exact Lyapunov solution of the plant with the gust shaping filter "
      "and by adaptive frequency-domain integration with the true spectrum; both are compared.\n"
      "  table 'rms': output,unit,rms,abar,n0,rate_rms,method,rms_lyapunov,rms_frequency,"
      "rms_rel_diff\n"
      "--discrete: CS/FAR 25.341 1-cos gusts over gradient lengths H, U_ds = U_ref F_g "
      "(H/107)^(1/6);\n"
      "  table 'cases': output,unit,H_m,u_ds,peak_max,time_of_max,peak_min,time_of_min,critical;"
      " table 'peaks': output,unit,peak,critical_H_m,time_s\n"
      "--study FILE.yaml: a grid of plants, operating points (at:) and turbulence cases run in "
      "parallel, one tidy table 'cases' (case,plant,at,spectrum,scale_length,sigma,velocity, the "
      "'rms' columns, error).\n"
      "Gust rate and acceleration inputs of the plant (<gust>_rate, <gust>_accel) are part of "
      "the gust (folded in exactly, or through --rolloff). An unstable plant (flutter or "
      "divergence) has no RMS: an error naming its eigenvalues. A turbulence speed other than the "
      "plant's V, removed states that still drive "
      "kept ones and failed study cases are notes on stderr (and in the metadata).\n"};
  app.name("ase-gust");
  tool::setup_app(app,
                  "ase-gust plant.yaml --spectrum vonkarman --scale-length 762 --sigma 1 "
                  "--velocity 200 --outputs 'root_*' --format json");
  GustRunSpec s;
  tool::OutputOptions out;
  std::string study, psd_file, covariance_file, histories_file, method = "both";
  int psd_points = 400;
  app.add_option("PLANT", s.plant,
                 "state-space model file (any readable format), or a model file linearized at "
                 "--at (kind: aeroelastic or rotor)");
  app.add_option("--at", s.at,
                 "operating point of a model-file PLANT, e.g. V=150,altitude=3000 (aeroelastic: "
                 "V/velocity, rho/density, altitude, Mach/mach, dynamic_pressure/q, "
                 "docs/aeroelastic.md; rotor: rotor_speed, advance_ratio, ...); the default "
                 "operating point of every model-file plant of a study without at:");
  app.add_option("--spectrum", s.spectrum, "dryden or vonkarman (default vonkarman)")
      ->check(CLI::IsMember({"dryden", "vonkarman", "von-karman", "von_karman"}));
  app.add_option("--scale-length", s.scale_length,
                 "turbulence scale length L, m (default 762 = 2500 ft)");
  app.add_option("--sigma", s.sigma, "RMS gust velocity, m/s (default 1: results are then A-bar)");
  app.add_option("--velocity", s.velocity,
                 "turbulence speed (true airspeed) V, m/s (default: the plant's operating point "
                 "V; another value is a note)");
  app.add_option("--outputs", s.plant_options.outputs,
                 "outputs: comma-separated names or globs (default all)");
  app.add_option("--gust-input", s.plant_options.gust_input,
                 "disturbance or control input carrying the gust velocity (m/s), with its "
                 "<name>_rate and <name>_accel columns if any; default: the only disturbance "
                 "that is not another's rate or acceleration");
  app.add_option("--rolloff", s.plant_options.rolloff,
                 "roll-off wr (rad/s) of the gust when an output feeds through its rate or "
                 "acceleration (default 10 x the largest |eigenvalue|)");
  app.add_option("--exclude-states", s.plant_options.exclude_states,
                 "states to remove (names or globs), e.g. rigid-body modes");
  app.add_option("--vk-order", s.options.von_karman_order,
                 "order of the rational von Karman fit of the Lyapunov path (1..12, default 6)")
      ->check(CLI::Range(1, 12));
  app.add_option("--method", method, "lyapunov, frequency or both (default both)")
      ->check(CLI::IsMember({"lyapunov", "frequency", "both"}));
  app.add_option("--rtol", s.options.relative_tolerance,
                 "frequency path relative tolerance (default 1e-9)");
  app.add_option("--psd", psd_file, "write output PSDs (one-sided, per rad/s) to this CSV");
  app.add_option("--psd-points", psd_points, "points of the log-spaced PSD grid (default 400)")
      ->check(CLI::Range(2, 1000000));
  app.add_option("--covariance", covariance_file,
                 "write the covariance and correlation matrices to this CSV");
  app.add_flag("--discrete", s.discrete, "1-cos discrete gusts instead of continuous turbulence");
  app.add_option("--gradients", s.gradients,
                 "gradient lengths H, m: comma list or START:STEP:STOP (default 12 values 9..107)");
  app.add_option(
      "--u-ref", s.u_ref,
      "reference gust velocity U_ref, m/s EAS (default from --altitude per CS-25.341(a)(5))");
  app.add_option("--altitude", s.altitude, "altitude for the default U_ref, m (default 0)");
  app.add_flag("--at-vd", s.at_vd, "halve U_ref (design dive speed V_D, CS-25.341(a)(5)(ii))");
  app.add_option("--fg", s.f_g, "flight profile alleviation factor F_g (default 1)");
  app.add_option("--density-ratio", s.density_ratio,
                 "rho/rho0 to turn U_ds EAS into TAS (default 1)");
  app.add_option("--dt", s.dt, "time step, s (default automatic)");
  app.add_option("--t-end", s.t_end, "end time, s (default 2H/V + 3 periods of the slowest mode)");
  app.add_option("--histories", histories_file, "write the time histories of every H to this CSV");
  app.add_option("--study", study, "run the study file (YAML) instead of one PLANT");
  tool::add_threads_option(app, out);
  app.add_option("--jobs", out.threads, "the same as --threads (kept for old scripts)")
      ->check(CLI::Range(0, 1024));
  tool::add_output_options(app, out, "the result");
  return tool::run(app, argc, argv, [&] {
    s.options.method = method_from_string(method);
    s.covariance = !covariance_file.empty();
    s.psd_points = psd_file.empty() ? 0 : psd_points;
    s.histories = !histories_file.empty();
    ResultDocument doc;
    if (!study.empty()) {
      if (!s.plant.empty()) throw InputError("give either PLANT or --study, not both");
      if (s.discrete) throw InputError("--study runs continuous turbulence only (no --discrete)");
      const bool show = tool::progress_enabled(out.quiet);
      doc = run_gust_study_file(study, s, out.threads, [&](int d, int n) {
        if (show)
          std::cerr << "\rase-gust: case " << d << "/" << n << (d == n ? "\n" : "") << std::flush;
      });
    } else if (s.plant.empty()) {
      throw InputError("no PLANT given (or use --study FILE.yaml)");
    } else {
      doc = run_gust(s);
    }
    if (!out.quiet)
      for (const auto& [key, value] : doc.metadata)
        if (key.starts_with("note")) std::cerr << "ase-gust: note: " << value << "\n";
    if (!psd_file.empty()) write_table(doc, "psd", psd_file);
    if (!covariance_file.empty()) write_table(doc, "covariance", covariance_file);
    if (!histories_file.empty()) write_table(doc, "histories", histories_file);
    std::erase_if(doc.tables, [](const ResultTable& t) {
      return t.name == "psd" || t.name == "covariance" || t.name == "histories";
    });
    tool::write_output(out, doc, study.empty() ? OutputFormat::text : OutputFormat::csv);
  });
}
