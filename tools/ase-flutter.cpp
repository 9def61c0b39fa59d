// ase-flutter: V-g / V-f sweep of an aeroelastic model file by p-k on the tabulated GAFs or by
// the eigenvalue sweep of the rational state-space model; CSV table or JSON with crossings.
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "asekit/aeroelastic/aeroelastic_file.hpp"
#include "asekit/aeroelastic/flight_parameters.hpp"
#include "asekit/aeroelastic/pk_flutter.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/frequency_damping.hpp"
#include "asekit/core/sweep_range.hpp"
#include "asekit/io/atomic_file.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/io/result_writer.hpp"
#include "support/operating_overrides.hpp"
#include "support/tool_main.hpp"

namespace {

using namespace ase;

/// The points table and the crossings (core/axis_crossing.hpp, as ase-rlocus); CSV writes the
/// crossings to FILE_STEM.crossings.csv beside -o FILE (io/result_writer.hpp).
ResultDocument tables(const FlutterSweep& s) {
  ResultTable t("points", {{s.param, ""},
                           {"branch", ""},
                           {"freq_hz", "Hz"},
                           {"freq_damped_hz", "Hz"},
                           {"damping", ""},
                           {"real", "1/s"},
                           {"imag", "1/s"}});
  for (std::size_t p = 0; p < s.parameters.size(); ++p)
    for (Eigen::Index b = 0; b < s.eigenvalues.cols(); ++b) {
      const std::complex<double> l = s.eigenvalues(static_cast<Eigen::Index>(p), b);
      std::vector<TableCell> row{s.parameters[p], static_cast<long long>(b + 1)};
      for (const double v :
           {natural_frequency_hz(l), damped_frequency_hz(l), damping_ratio(l), l.real(), l.imag()})
        row.emplace_back(v);
      t.add_row(std::move(row));
    }
  return {"ase-flutter", {}, {std::move(t), crossing_table(axis_crossings(s))}};
}

/// JSON: method, param, density and the rows of both tables as `points` and `crossings`.
std::string to_json(const FlutterSweep& s, const std::string& method, double rho) {
  std::ostringstream o;
  write_result(o, tables(s), OutputFormat::json);
  nlohmann::json t = nlohmann::json::parse(o.str())["tables"], j{{"method", method}};
  j["param"] = s.param;
  if (rho > 0.0) j["density"] = rho;
  j["points"] = t["points"]["rows"];
  j["crossings"] = t["crossings"]["rows"];
  return j.dump(2) + "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Flutter sweep of an aeroelastic model (docs/aeroelastic.md): p-k on the tabulated GAFs\n"
      "(--method pk, default) or the eigenvalue sweep of the rational state-space model\n"
      "(--method ss). Columns velocity (m/s), branch, freq_hz = |s|/2pi, freq_damped_hz =\n"
      "|Im s|/2pi, damping = -Re s/|s| (> 0 stable), real, imag (s in 1/s). Crossings (flutter /\n"
      "divergence; parameter, value, branch, freq_hz, omega, direction, kind: the schema of\n"
      "ase-rlocus): JSON `crossings`, CSV FILE_STEM.crossings.csv beside -o FILE (on stdout\n"
      "after the points, under '# crossings').\n"};
  app.name("ase-flutter");
  tool::setup_app(app, "ase-flutter models/goland_wing/aeroelastic.yaml --sweep velocity=60:5:200");
  std::string model, sweep, method = "pk", format = "csv", output, interpolation;
  double density = -1.0;
  bool quiet = false;
  app.add_option("MODEL", model, "aeroelastic model file (YAML, kind: aeroelastic)")->required();
  std::string at;
  app.add_option("--sweep", sweep,
                 "velocity=START:STEP:STOP (m/s), density=... (kg/m^3) or altitude=... (m, ISA)")
      ->required();
  app.add_option("--at", at,
                 "fixed flight-condition values (docs/aeroelastic.md table: V/velocity, "
                 "rho/density, altitude, Mach/mach, dynamic_pressure/q), e.g. altitude=3000 "
                 "(ISA density) for a velocity sweep, V=150 or Mach=0.5 (V = Mach a(h)) for an "
                 "altitude sweep");
  app.add_option("--method", method, "pk (default) or ss")->check(CLI::IsMember({"pk", "ss"}));
  app.add_option("--interpolation", interpolation,
                 "p-k: interpolation of the GAF table in k, spline (default, natural cubic) or "
                 "linear");
  app.add_option("--format", format, "csv (default) or json")
      ->check(CLI::IsMember({"csv", "json"}));
  app.add_option("--density", density,
                 "air density (kg/m^3), the same as --at rho=...; default: the model's `density`");
  app.add_option("-o,--output", output, "output file (default: stdout)");
  app.add_flag("-q,--quiet", quiet, "no progress");
  return tool::run(app, argc, argv, [&] {
    const SweepRange range = parse_sweep_range(sweep, false, "--sweep", "velocity");
    // The swept parameter and the fixed ones are rows of the operating-point table
    // (aeroelastic/flight_parameters.hpp), combined by its rules at every value.
    const auto swept = flight_parameter_name(range.name);
    if (!swept || (*swept != op::velocity && *swept != op::density && *swept != op::altitude))
      throw InputError("--sweep: parameter '" + range.name +
                       "', expected velocity (V), density (rho) or altitude");
    const std::string param = *swept == op::velocity  ? "velocity"
                              : *swept == op::density ? "density"
                                                      : "altitude";
    OperatingPoint fixed = parse_operating_point(at, "--at");
    if (density > 0.0) {
      if (fixed.get(op::density) || fixed.get("density"))
        throw InputError("--density and --at rho both give the density; give one of them");
      fixed.set(op::density, density);
    }
    const AeroelasticSetup s = read_aeroelastic_file(model);
    ConditionSweep cs{param, range.values(),
                      flight_condition_path(*swept, fixed, flight_defaults(s), model)};
    // Bad combinations fail here, before the sweep; the density of a velocity sweep is
    // reported when it is the same at every speed.
    const FlightCondition first = cs.at(cs.values.front()), last = cs.at(cs.values.back());
    const double rho = param == "velocity" && first.density == last.density ? first.density : -1.0;
    PkOptions pk;
    if (!interpolation.empty()) {
      if (method != "pk") throw InputError("--interpolation applies to --method pk");
      pk.interpolation = gaf_interpolation_from_string(interpolation);
    }
    const FlutterSweep r = method == "pk" ? pk_flutter(s.structure, s.gaf, cs, pk)
                                          : ss_flutter(s.structure, s.fit, cs);
    if (format == "csv") {
      write_result(output, tables(r), OutputFormat::csv, std::cout);
    } else if (output.empty()) {
      std::cout << to_json(r, method, rho);
    } else {
      write_text_atomically(output, [&](std::ostream& out) { out << to_json(r, method, rho); });
    }
    if (tool::progress_enabled(quiet))
      for (const FlutterCrossing& c : r.crossings)
        std::cerr << "ase-flutter: " << c.kind << " at " << c.param << " " << format_double(c.value)
                  << ", " << format_double(c.frequency_hz()) << " Hz (branch " << c.branch + 1
                  << ")\n";
  });
}
