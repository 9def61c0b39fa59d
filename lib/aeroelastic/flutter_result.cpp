#include "asekit/aeroelastic/flutter_result.hpp"

#include <algorithm>
#include <cmath>

#include "asekit/core/frequency_damping.hpp"

namespace ase {

double FlutterCrossing::frequency_hz() const { return hz_of_rad_per_s(omega); }

std::string crossing_kind(double omega, double omega_reference) {
  return omega <= 1e-6 * std::max(1.0, omega_reference) ? "divergence" : "flutter";
}

std::vector<AxisCrossing> axis_crossings(const FlutterSweep& sweep) {
  std::vector<AxisCrossing> out;
  for (const FlutterCrossing& c : sweep.crossings) {
    AxisCrossing a;
    a.parameter = c.param;
    a.value = c.value;
    a.branch = c.branch + 1;
    if (c.branch >= 0 && static_cast<std::size_t>(c.branch) < sweep.branch_names.size())
      a.branch_name = sweep.branch_names[static_cast<std::size_t>(c.branch)];
    a.omega = c.omega;
    a.direction = c.direction;
    a.kind = c.kind;
    out.push_back(std::move(a));
  }
  return out;
}

std::vector<ResultTable> flutter_tables(const FlutterSweep& s) {
  const std::string unit = s.param == "velocity"  ? "m/s"
                           : s.param == "density" ? "kg/m^3"
                           : s.param == "altitude" ? "m"
                                                   : "";
  ResultTable t("points", {{s.param, unit},
                           {"branch", ""},
                           {"freq_hz", "Hz"},
                           {"freq_damped_hz", "Hz"},
                           {"damping", ""},
                           {"real", "1/s"},
                           {"imag", "1/s"}});
  for (std::size_t p = 0; p < s.parameters.size(); ++p)
    for (Eigen::Index b = 0; b < s.eigenvalues.cols(); ++b) {
      const std::complex<double> l = s.eigenvalues(static_cast<Eigen::Index>(p), b);
      t.add_row({s.parameters[p], static_cast<long long>(b + 1), natural_frequency_hz(l),
                 damped_frequency_hz(l), damping_ratio(l), l.real(), l.imag()});
    }
  return {std::move(t), crossing_table(axis_crossings(s), unit)};
}

}  // namespace ase
