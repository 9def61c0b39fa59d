// ase-simulate: nonlinear time simulation of a rotor model from its trim (adaptive
// Dormand-Prince), used to check the linearization and to run manoeuvres.
#include <cmath>
#include <iostream>

#include "asekit/core/error.hpp"
#include "asekit/core/ode.hpp"
#include "asekit/io/atomic_file.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/rotor/rotor_file.hpp"
#include "support/operating_overrides.hpp"
#include "support/tool_main.hpp"

namespace {
std::string signal_names(const ase::SignalList& list) {
  std::string out;
  for (const auto& s : list) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace ase;
  CLI::App app{
      "Simulates a rotor model in time from its trimmed orbit. Inputs are added to the trim\n"
      "controls from t = 0: --input theta0=0.01 (a step), disturbances likewise\n"
      "(--input w_gust=2). CSV columns: time, then every state, then every output."};
  app.name("ase-simulate");
  tool::setup_app(app,
                  "ase-simulate models/rotor_flap_hover/rotor.yaml --time 2 --input theta0=0.01 -o "
                  "history.csv");
  std::string model_path, at, input, output;
  double duration = 0, dt = 0;
  bool no_trim = false;
  app.add_option("MODEL", model_path, "rotor model file")->required();
  app.add_option("--time", duration, "simulated time, s")->required()->check(ase::tool::positive_number());
  app.add_option("--output-step", dt, "output interval, s (default: 1/72 revolution)")
      ->check(ase::tool::positive_number());
  app.add_option("--input", input,
                 "input and disturbance steps from t = 0, e.g. theta0=0.01,w_gust=2");
  app.add_option("--at", at, "operating-point overrides");
  app.add_flag("--no-trim", no_trim,
               "start from zero states and the file's controls instead of the trim");
  app.add_option("-o,--output", output, "CSV file to write")->required();
  return tool::run(app, argc, argv, [&] {
    RotorSpec spec = read_rotor_spec(model_path);
    for (const auto& [k, v] : tool::parse_overrides(at)) apply_override(spec, k, v);
    RotorParameters params = spec.rotor;
    Vector x0 = Vector::Zero(RotorModel(params).num_states()), u = spec.controls;
    if (!no_trim) {
      const RotorTrim rt = trim_rotor(spec);
      if (!rt.trim.converged) throw NumericalError(model_path + ": " + rt.trim.message);
      params = rt.rotor;
      x0 = rt.trim.x0;
      u = rt.trim.u;
    }
    const RotorModel model(params);
    Vector w = Vector::Zero(model.num_disturbances());
    for (const auto& [k, v] : tool::parse_overrides(input, "--input")) {
      if (int i = find_signal(model.inputs(), k); i >= 0)
        u(i) += v;
      else if (int j = find_signal(model.disturbances(), k); j >= 0)
        w(j) += v;
      else
        throw SignalError("--input: '" + k + "' is neither an input nor a disturbance (inputs " +
                          signal_names(model.inputs()) + "; disturbances " +
                          signal_names(model.disturbances()) + ")");
    }
    if (!(dt > 0)) dt = model.period() / 72.0;
    std::vector<double> times;
    for (long k = 0; k * dt <= duration * (1 + 1e-12); ++k)
      times.push_back(static_cast<double>(k) * dt);
    const OdeRhs f = [&](double t, const Vector& x) {
      Vector xd;
      model.evaluate(t, x, u, w, &xd, nullptr);
      return xd;
    };
    const OdeSolution sol = integrate_adaptive(f, 0.0, x0, times);
    write_text_atomically(output, [&](std::ostream& out) {
      out << "time";
      for (const auto& s : model.states()) out << "," << s.name;
      for (const auto& s : model.outputs()) out << "," << s.name;
      out << "\n";
      Vector y;
      for (size_t k = 0; k < sol.times.size(); ++k) {
        model.evaluate(sol.times[k], sol.states[k], u, w, nullptr, &y);
        out << format_double(sol.times[k]);
        for (Eigen::Index i = 0; i < sol.states[k].size(); ++i)
          out << "," << format_double(sol.states[k](i));
        for (Eigen::Index i = 0; i < y.size(); ++i) out << "," << format_double(y(i));
        out << "\n";
      }
    });
    std::cerr << "ase-simulate: " << sol.times.size() << " samples over " << duration << " s ("
              << sol.steps_accepted << " steps) -> " << output << "\n";
  });
}
