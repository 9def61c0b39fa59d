// ase-flutter: V-g / V-f sweep of an aeroelastic model file by p-k on the tabulated GAFs or by
// the eigenvalue sweep of the rational state-space model; CSV table or JSON with crossings.
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "aeroelastic/aeroelastic_file.hpp"
#include "aeroelastic/pk_flutter.hpp"
#include "analysis/sweep_range.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/number_format.hpp"
#include "support/tool_main.hpp"

namespace {

using namespace ase;

std::string to_csv(const FlutterSweep& s) {
  std::ostringstream o;
  o << "velocity,branch,freq_hz,damping,real,imag\n";
  for (std::size_t p = 0; p < s.parameters.size(); ++p)
    for (Eigen::Index b = 0; b < s.eigenvalues.cols(); ++b) {
      const std::complex<double> l = s.eigenvalues(static_cast<Eigen::Index>(p), b);
      o << format_double(s.parameters[p]) << ',' << (b + 1) << ','
        << format_double(std::abs(l.imag()) / (2.0 * std::numbers::pi)) << ','
        << format_double(FlutterSweep::damping(l)) << ',' << format_double(l.real()) << ','
        << format_double(l.imag()) << '\n';
    }
  return o.str();
}

nlohmann::json crossings_json(const FlutterSweep& s) {
  nlohmann::json list = nlohmann::json::array();
  for (const FlutterCrossing& c : s.crossings)
    list.push_back({{"param", c.param},
                    {"value", c.value},
                    {"freq_hz", c.frequency_hz()},
                    {"omega", c.omega},
                    {"branch", c.branch + 1},
                    {"branch_name", s.branch_names.at(static_cast<std::size_t>(c.branch))},
                    {"direction", c.direction > 0 ? "unstable" : "stable"},
                    {"kind", c.kind}});
  return list;
}

std::string to_json(const FlutterSweep& s, const std::string& method, double rho) {
  nlohmann::json j;
  j["method"] = method;
  j["density"] = rho;
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t p = 0; p < s.parameters.size(); ++p)
    for (Eigen::Index b = 0; b < s.eigenvalues.cols(); ++b) {
      const std::complex<double> l = s.eigenvalues(static_cast<Eigen::Index>(p), b);
      rows.push_back({{"velocity", s.parameters[p]},
                      {"branch", b + 1},
                      {"freq_hz", std::abs(l.imag()) / (2.0 * std::numbers::pi)},
                      {"damping", FlutterSweep::damping(l)},
                      {"real", l.real()},
                      {"imag", l.imag()}});
    }
  j["points"] = rows;
  j["crossings"] = crossings_json(s);
  return j.dump(2) + "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Flutter sweep of an aeroelastic model (docs/aeroelastic.md): p-k on the tabulated GAFs\n"
      "(--method pk, default) or the eigenvalue sweep of the rational state-space model\n"
      "(--method ss). Columns velocity (m/s), branch, freq_hz = |Im s|/2pi, damping = -Re s/|s|\n"
      "(> 0 stable), real, imag (s in 1/s). JSON adds `crossings` (flutter / divergence "
      "points).\n"};
  app.name("ase-flutter");
  tool::setup_app(app, "ase-flutter models/goland_wing/aeroelastic.yaml --sweep velocity=60:5:200");
  std::string model, sweep, method = "pk", format = "csv", output;
  double density = -1.0;
  bool quiet = false;
  app.add_option("MODEL", model, "aeroelastic model file (YAML, kind: aeroelastic)")->required();
  app.add_option("--sweep", sweep, "velocity=START:STEP:STOP (m/s)")->required();
  app.add_option("--method", method, "pk (default) or ss")->check(CLI::IsMember({"pk", "ss"}));
  app.add_option("--format", format, "csv (default) or json")
      ->check(CLI::IsMember({"csv", "json"}));
  app.add_option("--density", density, "air density (kg/m^3); default: the model's `density`");
  app.add_option("-o,--output", output, "output file (default: stdout)");
  app.add_flag("-q,--quiet", quiet, "no progress");
  return tool::run(app, argc, argv, [&] {
    const SweepRange range = parse_sweep_range(sweep, false, "--sweep", "velocity");
    if (range.name != "velocity" && range.name != "V")
      throw InputError("--sweep: parameter '" + range.name + "', expected velocity");
    const AeroelasticSetup s = read_aeroelastic_file(model);
    const double rho = density > 0.0 ? density : s.density;
    const FlutterSweep r = method == "pk" ? pk_flutter(s.structure, s.gaf, rho, range.values())
                                          : ss_flutter(s.structure, s.fit, rho, range.values());
    const std::string text = format == "csv" ? to_csv(r) : to_json(r, method, rho);
    if (output.empty())
      std::cout << text;
    else
      write_text_atomically(output, [&](std::ostream& out) { out << text; });
    if (tool::progress_enabled(quiet))
      for (const FlutterCrossing& c : r.crossings)
        std::cerr << "ase-flutter: " << c.kind << " at velocity " << format_double(c.value)
                  << " m/s, " << format_double(c.frequency_hz()) << " Hz (branch " << c.branch + 1
                  << ")\n";
  });
}
