// ase-response: frequency response (Bode) through the Hessenberg form and time responses by exact
// discretization. parse -> frequency_response() / simulate() (lib/analysis) -> CSV.
// Columns and options: docs/analysis-rlocus.md.
#include <cmath>
#include <iostream>

#include "asekit/analysis/frequency_response.hpp"
#include "asekit/analysis/time_response.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/sweep_range.hpp"
#include "asekit/io/atomic_file.hpp"
#include "asekit/io/matrix_file.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/io/number_format.hpp"
#include "support/tool_main.hpp"
#include "support/tool_output.hpp"

namespace {

using namespace ase;

/// Column of [B G] for a name: control inputs first, then disturbances.
int input_column(const StateSpace& sys, const std::string& name) {
  const int i = find_signal(sys.inputs(), name);
  if (i >= 0) return i;
  const int w = find_signal(sys.disturbances(), name);
  if (w >= 0) return sys.num_inputs() + w;
  SignalList all = sys.inputs();
  all.insert(all.end(), sys.disturbances().begin(), sys.disturbances().end());
  require_signal(all, name, "input or disturbance");  // throws with the closest names
  return -1;
}

void write_bode(const StateSpace& sys, int in, int out, const std::vector<double>& f_hz,
                std::ostream& os) {
  std::vector<double> omega(f_hz.size());
  for (std::size_t k = 0; k < f_hz.size(); ++k) omega[k] = 2 * M_PI * f_hz[k];
  const auto g = frequency_response(sys, {in}, {out}, omega);
  std::vector<std::complex<double>> v;
  for (const auto& m : g) v.push_back(m(0, 0));
  const auto phase = unwrapped_phase(v);
  os << "freq_hz,omega,magnitude,magnitude_db,phase_deg,real,imag\n";
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double mag = std::abs(v[k]);
    os << format_double(f_hz[k]) << ',' << format_double(omega[k]) << ',' << format_double(mag)
       << ',' << format_double(20 * std::log10(mag)) << ',' << format_double(phase[k] * 180 / M_PI)
       << ',' << format_double(v[k].real()) << ',' << format_double(v[k].imag()) << '\n';
  }
}

void write_time(const StateSpace& sys, const TimeResponse& r, const std::vector<int>& outputs,
                const std::string& input_name, std::ostream& os) {
  os << "time," << input_name;
  for (int o : outputs) os << ',' << sys.outputs()[static_cast<std::size_t>(o)].name;
  os << '\n';
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    os << format_double(r.time[k]) << ',' << format_double(r.input(row, 0));
    for (int o : outputs) os << ',' << format_double(r.outputs(row, o));
    os << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Frequency and time responses of a linear model.\n"
      "--bode: G(j w) = C (j w I - A)^-1 B + D from one input to one output on a frequency grid\n"
      "  (A reduced to Hessenberg form once, O(n^2) per frequency); CSV columns freq_hz, omega,\n"
      "  magnitude, magnitude_db, phase_deg (unwrapped), real, imag.\n"
      "--time SHAPE: response from rest to step, impulse, 1-cos, sine-sweep or a tabulated input,\n"
      "  by exact discretization (matrix exponential, first-order hold); CSV columns time, the\n"
      "  input, then every selected output (docs/analysis-rlocus.md).\n"};
  app.name("ase-response");
  ase::tool::setup_app(
      app, "ase-response plant.yaml --bode --from force2 --to acc2 --freq 0.01:10:400 -o bode.csv");
  std::string plant_file, from, to, freq, shape, table, output;
  bool bode = false, linear = false;
  double dt = 0.0, t_end = 0.0;
  InputSignal u;
  app.add_option("PLANT", plant_file, "model file (any readable format)")->required();
  app.add_flag("--bode", bode, "frequency response");
  app.add_option("--time", shape, "time response to step, impulse, 1-cos, sine-sweep or table")
      ->check(CLI::IsMember({"step", "impulse", "1-cos", "sine-sweep", "sweep", "table"}));
  app.add_option("--from", from, "input or disturbance name driven")->required();
  app.add_option("--to", to,
                 "output name (--bode: exactly one); --time: names or glob patterns, "
                 "comma-separated (default all)");
  app.add_option("--freq", freq, "START:STOP:N in Hz (N points, both ends; logarithmic spacing)");
  app.add_flag("--linear", linear, "linear frequency spacing instead of logarithmic");
  app.add_option("--dt", dt, "time step, s (--time)");
  app.add_option("--t-end", t_end, "end time, s (--time)");
  app.add_option("--amplitude", u.amplitude, "input amplitude (default 1; scales a table)");
  app.add_option("--start", u.start, "time the input starts, s (default 0)");
  app.add_option("--duration", u.duration, "1-cos pulse length or sweep duration, s (default 1)");
  app.add_option("--f0", u.f0_hz, "sine sweep start frequency, Hz (default 0.1)");
  app.add_option("--f1", u.f1_hz, "sine sweep end frequency, Hz (default 10)");
  app.add_option("--table", table,
                 "input table for --time table: CSV with two columns time (s), value");
  app.add_option("-o,--output", output, "write to this file instead of stdout");
  bool quiet = false;  // nothing is reported on stderr; accepted as by every tool
  ase::tool::add_quiet_option(app, quiet);
  return ase::tool::run(app, argc, argv, [&] {
    if (bode == !shape.empty()) throw InputError("give exactly one of --bode and --time SHAPE");
    const StateSpace sys = read_state_space(plant_file);
    const int in = input_column(sys, from);
    std::function<void(std::ostream&)> write;
    if (bode) {
      if (freq.empty()) throw InputError("--bode needs --freq START:STOP:N (Hz)");
      if (to.empty()) throw InputError("--bode needs --to OUTPUT");
      const int out = require_signal(sys.outputs(), to, "output");
      const auto f_hz = parse_point_count_range(freq, !linear, "--freq");
      write = [&, in, out, f_hz](std::ostream& os) { write_bode(sys, in, out, f_hz, os); };
    } else {
      if (!(dt > 0.0)) throw InputError("--time needs --dt > 0 (s), found " + format_double(dt));
      if (!(t_end > 0.0))
        throw InputError("--time needs --t-end > 0 (s), found " + format_double(t_end));
      u.shape = input_shape_from_string(shape);
      if (u.shape == InputShape::table) {
        if (table.empty()) throw InputError("--time table needs --table FILE.csv (time, value)");
        const Matrix t = read_matrix_file(table);
        if (t.cols() != 2) {
          throw InputError(table + ": " + std::to_string(t.cols()) +
                           " columns, expected 2 (time in s, value)");
        }
        for (Eigen::Index k = 0; k < t.rows(); ++k) {
          u.table_time.push_back(t(k, 0));
          u.table_value.push_back(t(k, 1));
        }
      }
      const auto outputs = select_signals(sys.outputs(), to, "output");
      const TimeResponse r = simulate(sys, in, u, dt, t_end);
      write = [&, r, outputs](std::ostream& os) { write_time(sys, r, outputs, from, os); };
    }
    if (output.empty())
      write(std::cout);
    else
      write_text_atomically(output, write);
  });
}
