// ase-rlocus: root loci and eigenvalue sweeps. parse -> sweep_eigenvalues() (lib/analysis/sweep)
// on a loop-gain family (gain_loop) or a re-linearizable model -> CSV or JSON; crossing summary
// on stderr. Columns and options: docs/analysis-rlocus.md.
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/gain_loop.hpp"
#include "analysis/modes.hpp"
#include "analysis/relinearizable.hpp"
#include "analysis/sweep.hpp"
#include "analysis/sweep_range.hpp"
#include "analysis/transmission_zeros.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/matrix_file.hpp"
#include "io/model_file.hpp"
#include "io/number_format.hpp"
#include "support/tool_main.hpp"

namespace {

using namespace ase;

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(' '), e = item.find_last_not_of(' ');
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

/// --feedback SPEC:  OUTS->INS  |  OUTS->INS:NUMBER  |  OUTS->INS:GAINS.csv  |  controller:FILE
GainLoop parse_feedback(const std::string& spec, const StateSpace& plant) {
  GainLoop loop;
  if (spec.rfind("controller:", 0) == 0) {
    const std::string file = spec.substr(11);
    if (file.empty()) throw InputError("--feedback '" + spec + "': expected controller:FILE");
    loop.controller = read_state_space(file);
    return loop;
  }
  const auto arrow = spec.find("->");
  if (arrow == std::string::npos) {
    throw InputError("--feedback '" + spec +
                     "': expected OUTPUTS->INPUTS[:GAIN or :GAINS.csv] or controller:FILE");
  }
  std::string rest = spec.substr(arrow + 2), gain;
  const auto colon = rest.find(':');
  if (colon != std::string::npos) {
    gain = rest.substr(colon + 1);
    rest = rest.substr(0, colon);
  }
  loop.outputs = split_names(spec.substr(0, arrow));
  loop.inputs = split_names(rest);
  if (loop.outputs.empty() || loop.inputs.empty()) {
    throw InputError("--feedback '" + spec + "': no output or no input names");
  }
  for (const auto& o : loop.outputs) require_signal(plant.outputs(), o, "output");
  for (const auto& i : loop.inputs) require_signal(plant.inputs(), i, "input");
  const auto ni = static_cast<Eigen::Index>(loop.inputs.size());
  const auto no = static_cast<Eigen::Index>(loop.outputs.size());
  double scalar = 1.0;
  if (gain.empty() || parse_double(gain, scalar)) {
    if (ni != no) {
      throw InputError("--feedback '" + spec + "': " + std::to_string(no) + " outputs and " +
                       std::to_string(ni) +
                       " inputs need a gain matrix file (inputs x outputs), e.g. :K.csv");
    }
    loop.K = scalar * Matrix::Identity(ni, no);
  } else {
    loop.K = read_matrix_file(gain);
    if (loop.K.rows() != ni || loop.K.cols() != no) {
      throw InputError(gain + ": gain matrix is " + std::to_string(loop.K.rows()) + "x" +
                       std::to_string(loop.K.cols()) + ", expected " + std::to_string(ni) + "x" +
                       std::to_string(no) + " (inputs x outputs of --feedback)");
    }
  }
  return loop;
}

GainLoop default_loop(const StateSpace& plant) {
  if (plant.num_inputs() != 1 || plant.num_outputs() != 1) {
    throw InputError("--feedback is required: the plant has " + std::to_string(plant.num_inputs()) +
                     " inputs and " + std::to_string(plant.num_outputs()) +
                     " outputs (give OUTPUTS->INPUTS[:GAIN], or controller:FILE)");
  }
  return GainLoop{{plant.outputs()[0].name}, {plant.inputs()[0].name}, Matrix::Identity(1, 1), {}};
}

/// Dominant-state labels through modes.hpp (participation factors); a member with Im < 0 takes
/// the label of its conjugate.
EigenvalueLabeler dominant_labeler(const SignalList& states, int count) {
  return [states, count](const Matrix& A, const ComplexVector& values) {
    ModalOptions o;
    o.max_dominant = count;
    const ModalResult r = modal_analysis(A, o);
    std::vector<std::string> labels(static_cast<std::size_t>(values.size()));
    if (!r.ok()) return labels;
    for (Eigen::Index k = 0; k < values.size(); ++k) {
      const std::complex<double> z = values(k).imag() < 0 ? std::conj(values(k)) : values(k);
      std::size_t best = 0;
      for (std::size_t m = 1; m < r.modes.size(); ++m) {
        if (std::abs(r.modes[m].eigenvalue - z) < std::abs(r.modes[best].eigenvalue - z)) best = m;
      }
      if (!r.modes.empty())
        labels[static_cast<std::size_t>(k)] = dominant_states_text(r.modes[best], states);
    }
    return labels;
  };
}

double damping_of(std::complex<double> z) { return z == 0.0 ? 0.0 : -z.real() / std::abs(z); }
double freq_hz_of(std::complex<double> z) { return std::abs(z) / (2 * M_PI); }

std::string csv_field(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void write_csv(const SweepResult& r, const ComplexVector& zeros, std::ostream& out) {
  for (Eigen::Index k = 0; k < zeros.size(); ++k) {
    out << "# zero," << format_double(zeros(k).real()) << ',' << format_double(zeros(k).imag())
        << '\n';
  }
  out << "param,branch,real,imag,freq_hz,damping,dominant_states\n";
  for (Eigen::Index k = 0; k < r.eigenvalues.rows(); ++k) {
    const std::string p = format_double(r.parameters[static_cast<std::size_t>(k)]);
    for (Eigen::Index b = 0; b < r.eigenvalues.cols(); ++b) {
      const auto z = r.eigenvalues(k, b);
      out << p << ',' << b + 1 << ',' << format_double(z.real()) << ',' << format_double(z.imag())
          << ',' << format_double(freq_hz_of(z)) << ',' << format_double(damping_of(z)) << ','
          << csv_field(r.labels.empty()
                           ? ""
                           : r.labels[static_cast<std::size_t>(k)][static_cast<std::size_t>(b)])
          << '\n';
    }
  }
}

nlohmann::json crossings_json(const SweepResult& r) {
  nlohmann::json c = nlohmann::json::array();
  for (const auto& x : r.crossings) {
    c.push_back({{"branch", x.branch + 1},
                 {"param", x.parameter},
                 {"freq_hz", x.frequency_hz()},
                 {"omega", x.omega},
                 {"direction", x.direction > 0 ? "to_unstable" : "to_stable"},
                 {"bracket", {x.bracket_low, x.bracket_high}}});
  }
  return c;
}

void write_json(const SweepResult& r, const ComplexVector& zeros, const nlohmann::json& head,
                std::ostream& out) {
  nlohmann::json doc = head;
  nlohmann::json z = nlohmann::json::array();
  for (Eigen::Index k = 0; k < zeros.size(); ++k) {
    z.push_back({{"real", zeros(k).real()}, {"imag", zeros(k).imag()}});
  }
  nlohmann::json points = nlohmann::json::array();
  for (Eigen::Index k = 0; k < r.eigenvalues.rows(); ++k) {
    nlohmann::json eig = nlohmann::json::array();
    for (Eigen::Index b = 0; b < r.eigenvalues.cols(); ++b) {
      const auto v = r.eigenvalues(k, b);
      eig.push_back({{"branch", b + 1},
                     {"real", v.real()},
                     {"imag", v.imag()},
                     {"freq_hz", freq_hz_of(v)},
                     {"damping", damping_of(v)},
                     {"dominant_states",
                      r.labels.empty()
                          ? ""
                          : r.labels[static_cast<std::size_t>(k)][static_cast<std::size_t>(b)]}});
    }
    points.push_back({{"param", r.parameters[static_cast<std::size_t>(k)]},
                      {"refined", r.refined[static_cast<std::size_t>(k)] != 0},
                      {"eigenvalues", eig}});
  }
  doc["zeros"] = z;
  doc["crossings"] = crossings_json(r);
  doc["evaluations"] = r.evaluations;
  doc["points"] = points;
  out << doc.dump(1) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Root locus and eigenvalue sweep: tracks every eigenvalue branch of the closed loop (or of "
      "a\n"
      "re-linearized model) over a parameter range, refines the step where branches come close, "
      "and\n"
      "locates crossings of the imaginary axis by bisection (summary on stderr).\n"
      "Feedback is positive: u += gain * K * y (a stabilizing loop has a negative gain).\n"
      "CSV columns: param, branch, real, imag, freq_hz (= |lambda|/2pi), damping (= "
      "-Re/|lambda|),\n"
      "dominant_states; leading '# zero,RE,IM' lines list the open-loop transmission zeros\n"
      "(docs/analysis-rlocus.md).\n"};
  app.name("ase-rlocus");
  ase::tool::setup_app(
      app, "ase-rlocus plant.yaml --sweep gain=0:-0.05:-5 --feedback 'acc2->force2' -o locus.csv");
  std::string plant_file, sweep, feedback, format, output;
  bool logarithmic = false, quiet = false;
  int threads = 0, dominant = 3, max_depth = 6;
  app.add_option("PLANT", plant_file, "plant or model file (any readable format)")->required();
  app.add_option("--sweep", sweep,
                 "PARAM=START:STEP:STOP; PARAM 'gain' is the loop gain, any other name an "
                 "operating-point parameter of a re-linearizable model (V, rho, Mach, ...)")
      ->required();
  app.add_flag("--log", logarithmic, "logarithmic spacing: STEP is the ratio between values");
  app.add_option("--feedback", feedback,
                 "OUTPUTS->INPUTS (unit gain), OUTPUTS->INPUTS:NUMBER, OUTPUTS->INPUTS:K.csv (K: "
                 "inputs x outputs), or controller:FILE (dynamic controller whose inputs are named "
                 "as plant outputs and outputs as plant inputs); default y->u for a SISO plant");
  app.add_option("--format", format, "csv or json (default from the extension of -o, else csv)")
      ->check(CLI::IsMember({"csv", "json"}));
  app.add_option("-o,--output", output, "write to this file instead of stdout");
  app.add_option("--threads", threads, "worker threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  app.add_option("--dominant", dominant,
                 "dominant states listed per eigenvalue (default 3, 0 = none)")
      ->check(CLI::Range(0, 1000));
  app.add_option("--refine-depth", max_depth,
                 "at most 2^N sub-steps per step where branches come close (default 6)")
      ->check(CLI::Range(0, 20));
  app.add_flag("-q,--quiet", quiet, "no progress and no crossing summary on stderr");
  return ase::tool::run(app, argc, argv, [&] {
    const SweepRange range = parse_sweep_range(sweep, logarithmic, "--sweep");
    const std::vector<double> values = range.values();
    SweepOptions options;
    options.threads = threads;
    options.logarithmic = logarithmic;
    options.max_refinement_depth = max_depth;
    nlohmann::json head{{"tool", "ase-rlocus"},      {"plant", plant_file},
                        {"parameter", range.name},   {"start", range.start},
                        {"step", range.step},        {"stop", range.stop},
                        {"logarithmic", logarithmic}};
    StateMatrixFunction a_of_p;
    ComplexVector zeros;
    SignalList states;
    if (range.name == "gain") {
      const StateSpace plant = read_state_space(plant_file);
      const GainLoop loop =
          feedback.empty() ? default_loop(plant) : parse_feedback(feedback, plant);
      a_of_p = gain_loop_state_matrix(plant, loop);
      states = close_gain_loop(plant, loop, 0.0).states();
      zeros = transmission_zeros(open_loop(plant, loop));
      head["feedback"] = feedback.empty() ? loop.outputs[0] + "->" + loop.inputs[0] : feedback;
    } else {
      if (!feedback.empty()) {
        throw InputError("--feedback applies to a gain sweep (--sweep gain=...), not to '" +
                         range.name + "'");
      }
      std::shared_ptr<const RelinearizableModel> model =
          open_relinearizable(plant_file, range.name);
      a_of_p = operating_point_state_matrix(model, range.name);
      OperatingPoint op = model->nominal();
      op.set(range.name, values.front());
      states = model->linearize(op).states();
    }
    if (dominant > 0) options.labeler = dominant_labeler(states, dominant);
    const bool progress = ase::tool::progress_enabled(quiet);
    if (progress) {
      options.progress = [](std::size_t done, std::size_t total) {
        std::cerr << "\rase-rlocus: " << done << "/" << total << " points" << std::flush;
      };
    }
    const SweepResult result = sweep_eigenvalues(a_of_p, values, options);
    if (progress) std::cerr << "\n";
    if (format.empty())
      format = !output.empty() && lower_extension(output) == ".json" ? "json" : "csv";
    auto write = [&](std::ostream& out) {
      if (format == "json")
        write_json(result, zeros, head, out);
      else
        write_csv(result, zeros, out);
    };
    if (output.empty())
      write(std::cout);
    else
      write_text_atomically(output, write);
    if (!quiet) {
      std::cerr << "ase-rlocus: " << result.parameters.size() << " points (" << values.size()
                << " on the grid), " << result.eigenvalues.cols() << " branches, "
                << result.crossings.size() << " crossing(s) of the imaginary axis\n";
      for (const auto& c : result.crossings) {
        std::cerr << "  branch " << c.branch + 1 << ": " << range.name << " = "
                  << format_double(c.parameter) << ", " << format_double(c.frequency_hz())
                  << " Hz (" << format_double(c.omega) << " rad/s), "
                  << (c.direction > 0 ? "becomes unstable" : "becomes stable") << "\n";
      }
    }
  });
}
