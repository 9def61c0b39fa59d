// ase-simulate: nonlinear time simulation of a rotor model from its trim
// (rotor/rotor_simulation.hpp), used to check the linearization and to run manoeuvres.
#include <iostream>

#include "asekit/rotor/rotor_simulation.hpp"
#include "support/operating_overrides.hpp"
#include "support/tool_main.hpp"
#include "support/tool_output.hpp"

int main(int argc, char** argv) {
  using namespace ase;
  CLI::App app{
      "Simulates a rotor model in time from its trimmed orbit. Inputs are added to the trim\n"
      "controls from t = 0: --input theta0=0.01 (a step), disturbances likewise\n"
      "(--input w_gust=2). Table `history`: time, then every state, then every output\n"
      "(CSV by default; --format json carries the units)."};
  app.name("ase-simulate");
  tool::setup_app(app,
                  "ase-simulate models/rotor_flap_hover/rotor.yaml --time 2 --input theta0=0.01 -o "
                  "history.csv");
  std::string model_path, at, input;
  RotorSimulationOptions o;
  bool no_trim = false;
  tool::OutputOptions out;
  app.add_option("MODEL", model_path, "rotor model file")->required();
  app.add_option("--time", o.duration, "simulated time, s")
      ->required()
      ->check(ase::tool::positive_number());
  app.add_option("--output-step", o.output_step, "output interval, s (default: 1/72 revolution)")
      ->check(ase::tool::positive_number());
  app.add_option("--input", input,
                 "input and disturbance steps from t = 0, e.g. theta0=0.01,w_gust=2");
  app.add_option("--at", at, "operating-point overrides");
  app.add_flag("--no-trim", no_trim,
               "start from zero states and the file's controls instead of the trim");
  tool::add_output_options(app, out, "the history");
  return tool::run(app, argc, argv, [&] {
    RotorSpec spec = read_rotor_spec(model_path);
    for (const auto& [k, v] : tool::parse_overrides(at)) apply_override(spec, k, v);
    o.steps = tool::parse_overrides(input, "--input");
    o.from_trim = !no_trim;
    const RotorSimulation sim = simulate_rotor(spec, o);
    ResultDocument doc;
    doc.tool = "ase-simulate";
    doc.metadata = {{"model", model_path}, {"input", input}, {"at", at}};
    doc.tables.push_back(sim.history);
    tool::write_output(out, doc, OutputFormat::csv);
    if (!out.quiet)
      std::cerr << "ase-simulate: " << sim.history.rows.size() << " samples over " << o.duration
                << " s (" << sim.steps_accepted << " steps)"
                << (out.output.empty() ? "" : " -> " + out.output) << "\n";
  });
}
