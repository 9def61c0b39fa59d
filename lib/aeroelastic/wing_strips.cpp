#include "asekit/aeroelastic/wing_strips.hpp"

#include <cmath>

#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

StripModel wing_strip_model(const ModalModel& mm, double span,
                            const WingStripOptions& o) {
  if (o.strips < 1 || !(span > 0.0))
    throw InputError("wing strips: need strips >= 1 and span > 0 (found " +
                     std::to_string(o.strips) + " strips)");
  StripModel m;
  m.reference_semichord = o.semichord;
  m.gust_reference_x = o.gust_reference_x;
  const double dy = span / o.strips;
  const bool flap = o.hinge < 1.0 && o.flap_end > o.flap_start;
  const int n = mm.num_modes();
  m.modes.resize(n);
  for (int j = 0; j < n; ++j)
    m.modes[j].name = j < static_cast<int>(mm.model.dofs.size()) ? mm.model.dofs[j].name
                                                                 : "mode" + std::to_string(j + 1);
  StripShape flap_shape;
  flap_shape.name = o.flap_name;
  for (int s = 0; s < o.strips; ++s) {
    StripStation st;
    st.y = (s + 0.5) * dy;
    st.weight = dy;
    st.section.semichord = o.semichord;
    st.section.axis = o.axis;
    st.section.hinge = flap ? o.hinge : 1.0;
    m.stations.push_back(st);
    const Matrix sh = mm.shapes_at(st.y);  // rows u v w phi w' v'
    for (int j = 0; j < n; ++j) {
      m.modes[j].w.push_back(sh(2, j));
      m.modes[j].theta.push_back(-sh(3, j));
      m.modes[j].beta.push_back(0.0);
    }
    const bool in_flap = flap && st.y >= o.flap_start && st.y <= o.flap_end;
    flap_shape.w.push_back(0.0);
    flap_shape.theta.push_back(0.0);
    flap_shape.beta.push_back(in_flap ? 1.0 : 0.0);
  }
  if (flap) m.controls.push_back(flap_shape);
  if (o.gust) m.gusts.push_back("gust");
  return m;
}

}  // namespace ase

// ---- sensor and load coefficients -----------------------------------------------------------

namespace ase {

namespace {

double property(const PropertyTable& t, double xi) { return t.empty() ? 0.0 : t.at(xi); }

/// First and second derivatives at x of the cubic through the values f at 4 points of
/// [xa, xa + h] (exact for the element polynomials: w' is quadratic, phi at most cubic).
std::pair<double, double> cubic_derivatives(double xa, double h, const double (&f)[4], double x) {
  Eigen::Matrix4d V;
  Eigen::Vector4d rhs;
  for (int i = 0; i < 4; ++i) {
    const double s = (2.0 * i + 1.0) / 8.0;
    V(i, 0) = 1.0, V(i, 1) = s, V(i, 2) = s * s, V(i, 3) = s * s * s;
    rhs(i) = f[i];
  }
  const Eigen::Vector4d c = V.partialPivLu().solve(rhs);
  const double s = (x - xa) / h;
  const double d1 = c(1) + 2.0 * c(2) * s + 3.0 * c(3) * s * s, d2 = 2.0 * c(2) + 6.0 * c(3) * s;
  return {d1 / h, d2 / (h * h)};
}

void check_station(double y, double span, const std::string& what) {
  if (!(y >= 0.0 && y <= span))
    throw InputError(what + ": span station " + format_double(y) + " m outside the wing [0, " +
                     format_double(span) + "] m");
}

}  // namespace

StructuralOutputs wing_structural_outputs(const ModalModel& mm,
                                          const BeamModel& beam,
                                          const WingStripOptions& o, const std::vector<double>& k,
                                          const std::vector<SensorPoint>& sensors,
                                          const std::vector<LoadStation>& loads) {
  const double span = beam.length;
  const double lref = beam.reference_length > 0.0 ? beam.reference_length : beam.length;
  const int n = mm.num_modes(), nl = static_cast<int>(loads.size());
  const SectionTables& p = beam.properties;
  StructuralOutputs out;
  out.sensors = sensors;
  out.loads = loads;
  std::vector<std::string> names;
  auto unique = [&](const std::string& nm) {
    for (const std::string& s : names)
      if (s == nm) throw InputError("aeroelastic outputs: duplicate name '" + nm + "'");
    names.push_back(nm);
  };

  out.sensor_shapes = Matrix::Zero(static_cast<int>(sensors.size()), n);
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    unique(sensors[i].name);
    check_station(sensors[i].y, span, "sensor '" + sensors[i].name + "'");
    const Matrix sh = mm.shapes_at(sensors[i].y);  // rows u v w phi w' v'
    out.sensor_shapes.row(static_cast<int>(i)) = sh.row(2) + sensors[i].x * sh.row(3);
  }

  out.modal_loads = Matrix::Zero(3 * nl, n);
  out.inertia_loads = Matrix::Zero(3 * nl, n);
  const std::vector<double>& nodes = mm.node_x;
  for (int l = 0; l < nl; ++l) {
    const double y0 = loads[l].y;
    unique(loads[l].name);
    check_station(y0, span, "load station '" + loads[l].name + "'");
    // Modal displacement: the element holding y0 (the outboard one at a node).
    std::size_t e = 0;
    while (e + 2 < nodes.size() && nodes[e + 1] <= y0) ++e;
    const double xa = nodes[e], h = nodes[e + 1] - nodes[e];
    double slope[4], twist[4];
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < 4; ++i) {
        const Matrix sh = mm.shapes_at(xa + (2.0 * i + 1.0) / 8.0 * h);
        slope[i] = sh(4, j);
        twist[i] = sh(3, j);
      }
      const auto [w2, w3] = cubic_derivatives(xa, h, slope, y0);
      const double phi1 = cubic_derivatives(xa, h, twist, y0).first;
      const double d = 1e-6 * lref;
      const double ya = std::max(0.0, y0 - d), yb = std::min(span, y0 + d);
      const double ei = property(p.ei_flap, y0 / lref);
      const double dei =
          (property(p.ei_flap, yb / lref) - property(p.ei_flap, ya / lref)) / (yb - ya);
      out.modal_loads(3 * l, j) = ei * w2;
      out.modal_loads(3 * l + 1, j) = -(dei * w2 + ei * w3);
      out.modal_loads(3 * l + 2, j) = property(p.gj, y0 / lref) * phi1;
    }
    // Inertia outboard of y0: midpoint rule on 400 intervals (the fields are smooth cubics).
    const int nq = 400;
    const double dy = (span - y0) / nq;
    for (int q = 0; q < nq && dy > 0.0; ++q) {
      const double y = y0 + (q + 0.5) * dy, xi = y / lref;
      const double m = property(p.mass, xi);
      const double xcg = property(p.cg_y, xi) - property(p.ea_y, xi);
      const double ky = property(p.mass_radius_y, xi), kz = property(p.mass_radius_z, xi);
      const Matrix sh = mm.shapes_at(y);
      for (int j = 0; j < n; ++j) {
        const double zcg = sh(2, j) + xcg * sh(3, j);
        out.inertia_loads(3 * l, j) -= (y - y0) * m * zcg * dy;
        out.inertia_loads(3 * l + 1, j) -= m * zcg * dy;
        out.inertia_loads(3 * l + 2, j) -=
            (m * xcg * sh(2, j) + m * (xcg * xcg + ky * ky + kz * kz) * sh(3, j)) * dy;
      }
    }
    for (const PointMass& pm : beam.masses) {
      if (!(pm.x > y0)) continue;
      const Matrix sh = mm.shapes_at(pm.x);
      const double oy = pm.offset[1];
      for (int j = 0; j < n; ++j) {
        const double z = sh(2, j) + oy * sh(3, j);
        out.inertia_loads(3 * l, j) -= (pm.x - y0) * pm.mass * z;
        out.inertia_loads(3 * l + 1, j) -= pm.mass * z;
        out.inertia_loads(3 * l + 2, j) -= pm.mass * oy * z + pm.inertia[0] * sh(3, j);
      }
    }
  }

  // Aerodynamic load rows: the strip model with one extra "mode" per load whose shape weights
  // the strips outboard of the station (arm for bending, 1 for shear, -1 pitch for the torque:
  // theta = -phi); its GAF rows are the loads per unit q.
  if (nl > 0 && !k.empty()) {
    StripModel sm = wing_strip_model(mm, span, o);
    for (int l = 0; l < nl; ++l)
      for (int c = 0; c < 3; ++c) {
        StripShape s;
        s.name = "load_" + loads[l].name + "_" + std::to_string(c);
        for (const StripStation& st : sm.stations) {
          const bool outboard = st.y > loads[l].y;
          s.w.push_back(!outboard || c == 2 ? 0.0 : c == 0 ? st.y - loads[l].y : 1.0);
          s.theta.push_back(outboard && c == 2 ? -1.0 : 0.0);
          s.beta.push_back(0.0);
        }
        sm.modes.push_back(s);
      }
    const GafTable t = strip_theory_gaf(sm, k);
    out.k = t.k;
    const int nr = 3 * nl, nc = t.num_controls(), ng = t.num_gusts();
    for (int i = 0; i < t.num_k(); ++i) {
      ComplexMatrix r(nr, n + nc + ng);
      r << t.qhh[i].block(n, 0, nr, n), t.qhc[i].bottomRows(nr), t.qhg[i].bottomRows(nr);
      out.aero_loads.push_back(r);
    }
  }
  return out;
}

}  // namespace ase
