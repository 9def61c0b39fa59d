#include "asekit/structure/beam_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "asekit/core/error.hpp"

namespace ase {

const char* dof_kind_name(DofKind k) {
  static const char* names[] = {"u", "v", "w", "phi", "w'", "v'"};
  return names[static_cast<int>(k)];
}

double PropertyTable::at(double xi) const {
  if (x.size() == 1) return value[0];
  const auto it = std::upper_bound(x.begin(), x.end(), xi);
  std::size_t i = static_cast<std::size_t>(it - x.begin());
  i = std::clamp<std::size_t>(i, 1, x.size() - 1);
  const double t = (xi - x[i - 1]) / (x[i] - x[i - 1]);
  return value[i - 1] + t * (value[i] - value[i - 1]);
}

namespace {

std::string where(const BeamModel& b, const std::string& key) {
  std::string s = b.source.empty() ? "beam '" + b.name + "'" : b.source + ": beam '" + b.name + "'";
  return s + ", property '" + key + "'";
}

// Stations strictly increasing, values finite, the span [0, L/Lref] covered, and sign rules.
enum class Sign { any, nonnegative, positive };
void check_table(const BeamModel& b, const PropertyTable& t, const std::string& key, bool required,
                 Sign sign) {
  if (t.empty()) {
    if (required)
      throw InputError(where(b, key) + ": missing; expected a table of (x/L, value) pairs");
    return;
  }
  if (t.x.size() != t.value.size())
    throw InputError(where(b, key) + ": " + std::to_string(t.x.size()) + " stations but " +
                     std::to_string(t.value.size()) + " values");
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    if (!std::isfinite(t.x[i]) || !std::isfinite(t.value[i]))
      throw InputError(where(b, key) + ": non-finite entry at station " + std::to_string(i + 1));
    if (i > 0 && !(t.x[i] > t.x[i - 1])) {
      std::ostringstream os;
      os << where(b, key) << ": stations not increasing at entry " << i + 1 << " (x/L = " << t.x[i]
         << " after " << t.x[i - 1] << "); expected strictly increasing x/L";
      throw InputError(os.str());
    }
    const double v = t.value[i];
    if ((sign == Sign::positive && !(v > 0)) || (sign == Sign::nonnegative && v < 0)) {
      std::ostringstream os;
      os << where(b, key) << ": value " << v << " at x/L = " << t.x[i] << "; expected "
         << (sign == Sign::positive ? "> 0" : ">= 0");
      throw InputError(os.str());
    }
  }
  const double lref = b.reference_length > 0 ? b.reference_length : b.length;
  const double span_end = b.length / lref;
  const double tol = 1e-9;
  if (t.x.size() > 1 && (t.x.front() > tol || t.x.back() < span_end - 1e-6)) {
    std::ostringstream os;
    os << where(b, key) << ": stations cover x/L = " << t.x.front() << " .. " << t.x.back()
       << " but the beam spans 0 .. " << span_end << " (length " << b.length
       << " m, reference length " << lref << " m)";
    throw InputError(os.str());
  }
}

}  // namespace

void BeamModel::validate() const {
  const std::string who = (source.empty() ? "" : source + ": ") + "beam '" + name + "'";
  if (!(length > 0) || !std::isfinite(length))
    throw InputError(who + ": length " + std::to_string(length) + " m; expected > 0");
  if (reference_length < 0)
    throw InputError(who + ": reference_length " + std::to_string(reference_length) +
                     "; expected > 0");
  if (node_x.empty() && elements < 1)
    throw InputError(who + ": elements = " + std::to_string(elements) + "; expected >= 1");
  if (!node_x.empty()) {
    if (node_x.size() < 2 || std::abs(node_x.front()) > 1e-12 ||
        std::abs(node_x.back() - length) > 1e-9 * length)
      throw InputError(who + ": nodes must run from 0 to the length " + std::to_string(length));
    for (std::size_t i = 1; i < node_x.size(); ++i)
      if (!(node_x[i] > node_x[i - 1]))
        throw InputError(who + ": node positions not increasing at node " + std::to_string(i + 1));
  }
  if (axial_order < 1 || axial_order > 3 || torsion_order < 1 || torsion_order > 3)
    throw InputError(who + ": axial_order/torsion_order must be 1, 2 or 3 (found " +
                     std::to_string(axial_order) + ", " + std::to_string(torsion_order) + ")");
  if (gauss_points < 2 || gauss_points > 10)
    throw InputError(who + ": gauss_points = " + std::to_string(gauss_points) +
                     "; expected 2..10");
  if (!active.axial && !active.lag && !active.flap && !active.torsion)
    throw InputError(who + ": no active DOF; expected at least one of axial, lag, flap, torsion");
  const auto& p = properties;
  check_table(*this, p.mass, "mass", true, Sign::positive);
  check_table(*this, p.ei_flap, "ei_flap", active.flap, Sign::nonnegative);
  check_table(*this, p.ei_lag, "ei_lag", active.lag, Sign::nonnegative);
  check_table(*this, p.ei_cross, "ei_cross", false, Sign::any);
  check_table(*this, p.gj, "gj", active.torsion, Sign::positive);
  check_table(*this, p.ea, "ea", active.axial, Sign::positive);
  check_table(*this, p.mass_radius_y, "mass_radius_y", false, Sign::nonnegative);
  check_table(*this, p.mass_radius_z, "mass_radius_z", false, Sign::nonnegative);
  check_table(*this, p.tension_radius, "tension_radius", false, Sign::nonnegative);
  for (auto [t, k] : {std::pair{&p.cg_y, "cg_y"}, {&p.cg_z, "cg_z"}, {&p.tc_y, "tc_y"},
                      {&p.tc_z, "tc_z"}, {&p.ea_y, "ea_y"}, {&p.ea_z, "ea_z"}, {&p.twist, "twist"}})
    check_table(*this, *t, k, false, Sign::any);
  // Torsion needs polar inertia, otherwise M is singular in phi.
  if (active.torsion && p.mass_radius_y.empty() && p.mass_radius_z.empty() && p.cg_y.empty() &&
      p.cg_z.empty())
    throw InputError(who + ": torsion is active but mass_radius_y, mass_radius_z and c.g. "
                     "offsets are all missing; the section has no polar inertia");
  const auto nx = nodes();
  auto on_node = [&](double x, const std::string& item) {
    for (double n : nx)
      if (std::abs(n - x) <= 1e-9 * length) return;
    throw InputError(who + ": " + item + " at x = " + std::to_string(x) +
                     " m is not at a node; place a node there (nodes: list)");
  };
  for (const auto& s : springs) {
    if (!(s.stiffness > 0))
      throw InputError(who + ": spring on " + dof_kind_name(s.dof) + " has stiffness " +
                       std::to_string(s.stiffness) + "; expected > 0");
    on_node(s.x, std::string("spring on ") + dof_kind_name(s.dof));
  }
  for (const auto& m : masses) {
    if (!(m.mass > 0))
      throw InputError(who + ": point mass '" + m.name + "' has mass " + std::to_string(m.mass) +
                       "; expected > 0");
    on_node(m.x, "point mass '" + m.name + "'");
  }
  if (rotation.hub_radius < 0 || !std::isfinite(rotation.speed))
    throw InputError(who + ": rotation hub_radius must be >= 0 and speed finite");
  for (double z : modal_damping)
    if (z < 0 || !std::isfinite(z))
      throw InputError(who + ": modal damping ratio " + std::to_string(z) + "; expected >= 0");
}

std::vector<double> BeamModel::nodes() const {
  if (!node_x.empty()) return node_x;
  if (mesh == MeshKind::stations) {
    const double lref = reference_length > 0 ? reference_length : length;
    std::vector<double> st{0.0, length};
    for (const PropertyTable* t : properties.all())
      for (double xi : t->x)
        if (xi * lref > 1e-9 * length && xi * lref < length * (1 - 1e-9)) st.push_back(xi * lref);
    std::sort(st.begin(), st.end());
    st.erase(std::unique(st.begin(), st.end(),
                         [&](double a, double b) { return b - a <= 1e-9 * length; }),
             st.end());
    std::vector<double> x{0.0};
    const double hmax = length / elements;
    for (std::size_t i = 1; i < st.size(); ++i) {
      const double a = st[i - 1], h = st[i] - a;
      const int parts = std::max(1, static_cast<int>(std::ceil(h / hmax - 1e-9)));
      for (int k = 1; k <= parts; ++k) x.push_back(k == parts ? st[i] : a + h * k / parts);
    }
    return x;
  }
  std::vector<double> x(static_cast<std::size_t>(elements) + 1);
  for (int i = 0; i <= elements; ++i) x[static_cast<std::size_t>(i)] = length * i / elements;
  return x;
}

}  // namespace ase
