// ase-export: converts a model between exchange formats (chosen by the output extension),
// optionally keeping only some inputs, disturbances and outputs.
#include <iostream>

#include "asekit/core/interconnect.hpp"
#include "asekit/io/model_file.hpp"
#include "support/tool_main.hpp"

namespace {

using namespace ase;

std::string format_list(bool for_writing) {
  std::string s;
  for (const auto& f : model_formats()) {
    if (for_writing ? !f.write : !f.read) continue;
    std::string ext;
    for (const auto& e : f.extensions) ext += (ext.empty() ? "" : " ") + e;
    s += "\n  " + ext + "  " + f.description;
  }
  return s;
}

/// Applies the signal selection; a second-order model becomes state space first, a periodic one
/// is selected sample by sample.
AnyModel apply_selection(const AnyModel& model, const std::string& source, const std::string& in,
                         const std::string& out, const std::string& dist) {
  if (in.empty() && out.empty() && dist.empty()) return model;
  if (const auto* p = std::get_if<PeriodicStateSpace>(&model)) {
    std::vector<StateSpace> samples;
    for (const auto& s : p->samples()) samples.push_back(select(s, in, out, dist));
    return PeriodicStateSpace(std::move(samples), p->azimuths(), p->rotor_speed());
  }
  return select(as_state_space(model, source), in, out, dist);
}

/// A model kind the target format cannot hold is converted when that loses nothing but the form:
/// second order -> state space, a periodic model of one sample -> that sample.
AnyModel fit_to_format(AnyModel model, const ModelFormat& target, const std::string& source) {
  if (std::holds_alternative<SecondOrderModel>(model) && !target.second_order)
    return as_state_space(model, source);
  if (const auto* p = std::get_if<PeriodicStateSpace>(&model); p && !target.periodic && p->num_samples() == 1)
    return p->sample(0);
  return model;
}

std::string summary(const AnyModel& model) {
  auto counts = [](const StateSpace& s) {
    return std::to_string(s.num_states()) + " states, " + std::to_string(s.num_inputs()) +
           " inputs, " + std::to_string(s.num_disturbances()) + " disturbances, " +
           std::to_string(s.num_outputs()) + " outputs";
  };
  if (const auto* s = std::get_if<StateSpace>(&model)) return "state space, " + counts(*s);
  if (const auto* p = std::get_if<PeriodicStateSpace>(&model))
    return "periodic state space (" + std::to_string(p->num_samples()) + " azimuths), " +
           counts(p->reference());
  const auto& m = std::get<SecondOrderModel>(model);
  return "second order, " + std::to_string(m.num_dofs()) + " DOFs (" +
         counts(m.to_state_space()) + ")";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Converts a model file to another exchange format, chosen by the extension of -o.\n"
               "Readable:" + format_list(false) + "\nWritable:" + format_list(true) + "\n"};
  app.name("ase-export");
  // (The parked turbine has no outputs: the example selects the oscillator's accelerations.)
  ase::tool::setup_app(app, "ase-export models/two_dof_oscillator/two_dof_oscillator.yaml -o "
                            "oscillator.mat --outputs 'acc*'");
  std::vector<std::string> inputs;
  std::string output, in_sel, out_sel, dist_sel;
  bool quiet = false, first_order = false;
  app.add_option("IN", inputs,
                 "model file(s); several OpenFAST .lin files at different azimuths form one "
                 "periodic model")
      ->required();
  app.add_option("-o,--output", output, "file to write; its extension selects the format")
      ->required();
  app.add_option("--inputs", in_sel,
                 "control inputs to keep: comma-separated names or glob patterns (* and ?), in "
                 "this order; default all");
  app.add_option("--outputs", out_sel, "outputs to keep (names or patterns); default all");
  app.add_option("--disturbances", dist_sel, "disturbances to keep (names or patterns); default all");
  app.add_flag("--state-space", first_order,
               "write the first-order form x' = A x + B u + G w (converts a second-order model, "
               "state order [q; q'])");
  app.add_flag("-q,--quiet", quiet, "no summary line on stderr");
  return ase::tool::run(app, argc, argv, [&] {
    std::vector<std::filesystem::path> paths(inputs.begin(), inputs.end());
    const ModelFormat& target = format_for(output, true);  // fail before reading large inputs
    AnyModel model = read_models(paths);
    if (first_order && std::holds_alternative<SecondOrderModel>(model))
      model = as_state_space(model, inputs.front());
    model = fit_to_format(apply_selection(model, inputs.front(), in_sel, out_sel, dist_sel), target,
                          inputs.front());
    write_model(model, output);
    if (!quiet)
      std::cerr << "ase-export: wrote " << output << " (" << target.name << "): " << summary(model)
                << "\n";
  });
}
