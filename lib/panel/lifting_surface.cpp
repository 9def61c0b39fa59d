#include "asekit/panel/lifting_surface.hpp"

#include <cmath>
#include <set>

#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

std::vector<double> uniform_divisions(int n) {
  if (n < 1) throw InputError("box count " + std::to_string(n) + ", expected >= 1");
  std::vector<double> d(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) d[static_cast<std::size_t>(i)] = static_cast<double>(i) / n;
  d.back() = 1.0;
  return d;
}

int BoxLayout::box_index(int id) const {
  for (int i = 0; i < num_boxes(); ++i)
    if (boxes[static_cast<std::size_t>(i)].id == id) return i;
  return -1;
}

double BoxLayout::total_area() const {
  double a = 0.0;
  for (const AeroBox& b : boxes) a += b.area;
  return a;
}

namespace {

void check_divisions(const LiftingPanel& p, const std::vector<double>& d, const char* what) {
  if (d.size() < 2 || d.front() != 0.0 || d.back() != 1.0)
    throw InputError(
        p.name + ": " + what + " divisions must run from 0 to 1 (found " +
        std::to_string(d.size()) + " values" +
        (d.empty() ? std::string()
                   : ", first " + format_double(d.front()) + ", last " + format_double(d.back())) +
        ")");
  for (std::size_t i = 1; i < d.size(); ++i)
    if (!(d[i] > d[i - 1]))
      throw InputError(p.name + ": " + what + " divisions " + format_double(d[i - 1]) + ", " +
                       format_double(d[i]) +
                       " are not strictly increasing: a box between them would have zero area");
}

}  // namespace

BoxLayout build_box_layout(std::vector<LiftingPanel> panels) {
  BoxLayout layout;
  std::set<int> ids;
  for (std::size_t ip = 0; ip < panels.size(); ++ip) {
    const LiftingPanel& p = panels[ip];
    if (!(p.root_chord >= 0.0) || !(p.tip_chord >= 0.0) || !(p.root_chord + p.tip_chord > 0.0))
      throw InputError(p.name + ": root chord " + format_double(p.root_chord) + ", tip chord " +
                       format_double(p.tip_chord) +
                       "; expected chords >= 0, not both 0 (a negative chord puts the trailing "
                       "edge ahead of the leading edge: points ordered inconsistently)");
    if (!p.root_leading_edge.allFinite() || !p.tip_leading_edge.allFinite())
      throw InputError(p.name + ": corner coordinates are not finite");
    const Vector3 edge = p.tip_leading_edge - p.root_leading_edge;
    const double span = std::hypot(edge.y(), edge.z());
    const double size = std::max({std::abs(edge.x()), span, p.root_chord, p.tip_chord});
    if (!(span > 1e-12 * size))
      throw InputError(p.name +
                       ": root and tip leading edges (points 1 and 4) have the same y and "
                       "z: the panel has no span (points ordered inconsistently?)");
    check_divisions(p, p.span_divisions, "span");
    check_divisions(p, p.chord_divisions, "chord");
    const double gamma = std::atan2(edge.z(), edge.y());
    const Vector3 normal(0.0, -std::sin(gamma), std::cos(gamma));
    const int ns = p.num_span_boxes(), nc = p.num_chord_boxes();
    for (int s = 0; s < ns; ++s) {
      const double f0 = p.span_divisions[static_cast<std::size_t>(s)];
      const double f1 = p.span_divisions[static_cast<std::size_t>(s) + 1];
      const double fm = 0.5 * (f0 + f1);
      auto le = [&](double f) { return Vector3(p.root_leading_edge + f * edge); };
      auto chord = [&](double f) { return p.root_chord + f * (p.tip_chord - p.root_chord); };
      for (int c = 0; c < nc; ++c) {
        const double g0 = p.chord_divisions[static_cast<std::size_t>(c)];
        const double g1 = p.chord_divisions[static_cast<std::size_t>(c) + 1];
        // A point at chord fraction g of the local chord at span fraction f.
        auto at = [&](double f, double g) {
          return Vector3(le(f) + Vector3::UnitX() * g * chord(f));
        };
        AeroBox b;
        b.id = p.first_box_id + s * nc + c;
        b.panel = static_cast<int>(ip);
        b.strip = s;
        b.row = c;
        const double q = g0 + 0.25 * (g1 - g0), t = g0 + 0.75 * (g1 - g0), m = 0.5 * (g0 + g1);
        b.inner_doublet = at(f0, q);
        b.outer_doublet = at(f1, q);
        b.load_point = at(fm, q);
        b.downwash_point = at(fm, t);
        b.centroid = at(fm, m);
        b.normal = normal;
        b.dihedral = gamma;
        b.chord = (g1 - g0) * chord(fm);
        b.span = (f1 - f0) * span;
        b.area = b.chord * b.span;
        b.group = p.group;
        if (!(b.area > 0.0))
          throw InputError(p.name + ": box " + std::to_string(b.id) + " has zero area (chord " +
                           format_double(b.chord) + ", span " + format_double(b.span) + ")");
        if (!ids.insert(b.id).second)
          throw InputError(p.name + ": box id " + std::to_string(b.id) +
                           " is used by another panel (box ids must be unique)");
        layout.boxes.push_back(b);
      }
    }
  }
  layout.panels = std::move(panels);
  return layout;
}

BoxMotion hinge_rotation(const AeroBox& box, const Vector3& origin, const Vector3& axis) {
  // The rotation moves a point p by axis x (p - origin); its x derivative is axis x e_x.
  return {box.normal.dot(axis.cross(box.centroid - origin)),
          box.normal.dot(axis.cross(Vector3::UnitX()))};
}

}  // namespace ase
