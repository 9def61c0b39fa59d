#include "asekit/core/axis_crossing.hpp"

#include <cmath>

#include "asekit/core/frequency_damping.hpp"

namespace ase {

double AxisCrossing::frequency_hz() const { return hz_of_rad_per_s(omega); }

std::string_view crossing_direction_name(int direction) {
  return direction > 0 ? "to_unstable" : "to_stable";
}

ResultTable crossing_table(const std::vector<AxisCrossing>& crossings,
                           const std::string& value_unit) {
  ResultTable t("crossings", {{"parameter", ""},
                              {"value", value_unit},
                              {"branch", ""},
                              {"branch_name", ""},
                              {"freq_hz", "Hz"},
                              {"omega", "rad/s"},
                              {"direction", ""},
                              {"kind", ""},
                              {"bracket_low", value_unit},
                              {"bracket_high", value_unit}});
  auto text = [](const std::string& s) { return s.empty() ? TableCell{} : TableCell{s}; };
  auto number = [](double v) { return std::isnan(v) ? TableCell{} : TableCell{v}; };
  for (const AxisCrossing& c : crossings)
    t.add_row({c.parameter, c.value, static_cast<long long>(c.branch), text(c.branch_name),
               c.frequency_hz(), c.omega, std::string(crossing_direction_name(c.direction)),
               text(c.kind), number(c.bracket_low), number(c.bracket_high)});
  return t;
}

}  // namespace ase
