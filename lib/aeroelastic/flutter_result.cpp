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

}  // namespace ase
