#include "asekit/analysis/gust_plant.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include "asekit/analysis/eigen_decomposition.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/frequency_damping.hpp"

namespace ase {
namespace {

std::string names_of(const SignalList& list) {
  std::string s;
  for (const auto& sig : list) s += (s.empty() ? "" : ", ") + sig.name;
  return s.empty() ? "(none)" : s;
}

bool any_nonzero(const Vector& v) { return v.size() > 0 && v.cwiseAbs().maxCoeff() > 0; }

}  // namespace

FoldedGust fold_gust_derivatives(const GustColumns& p, double rolloff) {
  FoldedGust f{p.A, p.C, p.g, p.d, {}, 0.0, {}};
  if (!p.has_derivatives) return f;
  // Outputs that keep a feed-through of w' or w'' after the change of variables.
  std::string white;
  for (Eigen::Index o = 0; o < p.C.rows(); ++o) {
    double residual = p.d1(o), scale = 1.0;
    for (Eigen::Index b = 0; b < p.C.cols(); ++b) {
      residual += p.C(o, b) * p.g2(b);
      scale += std::abs(p.C(o, b)) * (1.0 + std::abs(p.g2(b)));
    }
    if (std::abs(residual) > 1e-12 * scale || p.d2(o) != 0.0)
      white += (white.empty() ? "'" : ", '") + p.output_names[static_cast<std::size_t>(o)] + "'";
  }
  const Vector Ag2 = p.A * p.g2;
  if (white.empty()) {
    f.d += p.C * (p.g1 + Ag2);
    f.g += p.A * (p.g1 + Ag2);
    return f;
  }
  const int m = any_nonzero(p.g2) || any_nonzero(p.d2) ? 2 : 1;
  double wr = rolloff;
  if (wr <= 0) {
    const double lam =
        p.A.rows() > 0 ? eigen_decomposition(p.A, false).values.cwiseAbs().maxCoeff() : 0.0;
    wr = 10 * std::max(lam, 1.0);
  }
  // Roll-off states r (m), driven by w: r' = Ar r + br w; w_r^(k) = ck r + ek w.
  Matrix Ar = Matrix::Zero(m, m), c0(1, m), c1(1, m), c2 = Matrix::Zero(1, m);
  Vector br = Vector::Zero(m);
  double e1 = 0, e2 = 0;
  if (m == 1) {
    Ar(0, 0) = -wr;
    br(0) = wr;
    c0 << 1;
    c1 << -wr;
    e1 = wr;
  } else {
    Ar << -wr, 0, wr, -wr;
    br(0) = wr;
    c0 << 0, 1;
    c1 << wr, -wr;
    c2 << -2 * wr * wr, wr * wr;
    e2 = wr * wr;
  }
  const auto n = p.A.rows(), ny = p.C.rows();
  f.A = Matrix::Zero(n + m, n + m);
  f.A.topLeftCorner(n, n) = p.A;
  f.A.topRightCorner(n, m) = p.g * c0 + p.g1 * c1 + p.g2 * c2;
  f.A.bottomRightCorner(m, m) = Ar;
  f.g.resize(n + m);
  f.g.head(n) = p.g1 * e1 + p.g2 * e2;
  f.g.tail(m) = br;
  f.C.resize(ny, n + m);
  f.C.leftCols(n) = p.C;
  f.C.rightCols(m) = p.d * c0 + p.d1 * c1 + p.d2 * c2;
  f.d = p.d1 * e1 + p.d2 * e2;
  for (int k = 0; k < m; ++k) f.rolloff_states.push_back("gust_rolloff.x" + std::to_string(k + 1));
  f.rolloff = wr;
  std::ostringstream os;
  os << "outputs " << white << " of the plant feed through the gust "
     << (m == 2 ? "acceleration" : "rate") << " of '" << p.gust_input
     << "' (no finite RMS in Dryden or von Karman turbulence): the gust enters through "
     << (m == 2 ? "two roll-offs, 1/(1 + s/wr)^2" : "a roll-off 1/(1 + s/wr)") << ", wr = " << wr
     << " rad/s";
  f.warning = os.str();
  return f;
}

GustPlant extract_gust_plant(const StateSpace& sys, const GustPlantOptions& options) {
  GustPlant p;
  // The gust column: a disturbance first, else a control input of that name. Its derivatives
  // `<name>_rate` and `<name>_accel` (aeroelastic plants, docs/aeroelastic.md) are looked up in
  // the same list.
  const SignalList* list = nullptr;
  int column = -1;
  bool from_disturbances = true;
  if (options.gust_input.empty()) {
    // The only disturbance, or the only one whose derivatives are the others.
    std::vector<int> bases;
    for (int k = 0; k < sys.num_disturbances(); ++k) {
      const std::string& n = sys.disturbances()[static_cast<std::size_t>(k)].name;
      bool derivative = false;
      for (const char* suffix : {"_rate", "_accel"}) {
        const std::string sx = suffix;
        if (n.size() > sx.size() && n.compare(n.size() - sx.size(), sx.size(), sx) == 0 &&
            find_signal(sys.disturbances(), n.substr(0, n.size() - sx.size())) >= 0)
          derivative = true;
      }
      if (!derivative) bases.push_back(k);
    }
    if (bases.size() != 1)
      throw InputError(
          sys.num_disturbances() == 0
              ? "the model has no disturbance input: name a control input to treat as the gust "
                "velocity with --gust-input (inputs: " +
                    names_of(sys.inputs()) + ")"
              : "the model has " + std::to_string(sys.num_disturbances()) +
                    " disturbance inputs; choose one with --gust-input (disturbances: " +
                    names_of(sys.disturbances()) + ")");
    list = &sys.disturbances();
    column = bases.front();
  } else if (int k = find_signal(sys.disturbances(), options.gust_input); k >= 0) {
    list = &sys.disturbances();
    column = k;
  } else if (int j = find_signal(sys.inputs(), options.gust_input); j >= 0) {
    list = &sys.inputs();
    column = j;
    from_disturbances = false;
  } else {
    SignalList all = sys.disturbances();
    all.insert(all.end(), sys.inputs().begin(), sys.inputs().end());
    require_signal(all, options.gust_input, "gust input (disturbance or control input)");
  }
  const Matrix& Bfull = from_disturbances ? sys.G() : sys.B();
  const Matrix& Dfull = from_disturbances ? sys.H() : sys.D();
  p.gust_input = (*list)[static_cast<std::size_t>(column)].name;
  const Vector g_full = Bfull.col(column), d_full = Dfull.col(column);
  const int rate_col = find_signal(*list, p.gust_input + "_rate");
  const int accel_col = find_signal(*list, p.gust_input + "_accel");
  if (rate_col >= 0) p.gust_derivatives.push_back((*list)[static_cast<std::size_t>(rate_col)].name);
  if (accel_col >= 0)
    p.gust_derivatives.push_back((*list)[static_cast<std::size_t>(accel_col)].name);
  const Vector zero = Vector::Zero(sys.num_states()), zero_y = Vector::Zero(sys.num_outputs());
  const Vector g1_full = rate_col >= 0 ? Vector(Bfull.col(rate_col)) : zero;
  const Vector g2_full = accel_col >= 0 ? Vector(Bfull.col(accel_col)) : zero;
  const Vector d1_full = rate_col >= 0 ? Vector(Dfull.col(rate_col)) : zero_y;
  const Vector d2_full = accel_col >= 0 ? Vector(Dfull.col(accel_col)) : zero_y;

  const std::vector<int> outs = select_signals(sys.outputs(), options.outputs, "output");
  if (outs.empty()) throw InputError("--outputs '" + options.outputs + "' selects no output");
  std::vector<int> drop;
  if (!options.exclude_states.empty())
    drop = select_signals(sys.states(), options.exclude_states, "state");
  std::vector<int> keep;
  for (int i = 0; i < sys.num_states(); ++i)
    if (std::find(drop.begin(), drop.end(), i) == drop.end()) keep.push_back(i);
  const int n = static_cast<int>(keep.size()), ny = static_cast<int>(outs.size());
  p.A.resize(n, n);
  p.g.resize(n);
  Vector g1(n), g2(n);
  for (int a = 0; a < n; ++a) {
    p.g(a) = g_full(keep[static_cast<std::size_t>(a)]);
    g1(a) = g1_full(keep[static_cast<std::size_t>(a)]);
    g2(a) = g2_full(keep[static_cast<std::size_t>(a)]);
    p.state_names.push_back(
        sys.states()[static_cast<std::size_t>(keep[static_cast<std::size_t>(a)])].name);
    for (int b = 0; b < n; ++b)
      p.A(a, b) = sys.A()(keep[static_cast<std::size_t>(a)], keep[static_cast<std::size_t>(b)]);
  }
  // Fold the gust derivatives over every output (row-wise, so selecting rows afterwards is the
  // same as folding the selected ones), then select.
  GustColumns cols;
  cols.A = p.A;
  cols.g = p.g;
  cols.g1 = g1;
  cols.g2 = g2;
  cols.gust_input = p.gust_input;
  cols.has_derivatives = !p.gust_derivatives.empty();
  cols.C.resize(sys.num_outputs(), n);
  for (int o = 0; o < sys.num_outputs(); ++o)
    for (int b = 0; b < n; ++b) cols.C(o, b) = sys.C()(o, keep[static_cast<std::size_t>(b)]);
  cols.d = d_full;
  cols.d1 = d1_full;
  cols.d2 = d2_full;
  for (const auto& s : sys.outputs()) cols.output_names.push_back(s.name);
  FoldedGust f = fold_gust_derivatives(cols, options.rolloff);
  p.A = std::move(f.A);
  p.g = std::move(f.g);
  p.C.resize(ny, p.A.cols());
  p.d.resize(ny);
  for (int r = 0; r < ny; ++r) {
    const int o = outs[static_cast<std::size_t>(r)];
    p.C.row(r) = f.C.row(o);
    p.d(r) = f.d(o);
    p.output_names.push_back(sys.outputs()[static_cast<std::size_t>(o)].name);
    p.output_units.push_back(sys.outputs()[static_cast<std::size_t>(o)].unit);
  }
  p.state_names.insert(p.state_names.end(), f.rolloff_states.begin(), f.rolloff_states.end());
  p.rolloff = f.rolloff;
  if (!f.warning.empty()) p.warnings.push_back(f.warning);
  // A removed state that still drives a kept one changes the dynamics: say so.
  for (int i : drop) {
    double coupling = 0;
    for (int k : keep) coupling = std::max(coupling, std::abs(sys.A()(k, i)));
    if (coupling > 0) {
      std::ostringstream os;
      os << "removed state '" << sys.states()[static_cast<std::size_t>(i)].name
         << "' drives kept states (largest |A| entry " << coupling
         << "); the reduced plant ignores that coupling";
      p.warnings.push_back(os.str());
    }
  }
  return p;
}

void require_stable(const GustPlant& plant, double margin) {
  if (plant.num_states() == 0) return;
  require_stable_eigenvalues(eigen_decomposition(plant.A, false).values, margin);
}

void require_stable_eigenvalues(const ComplexVector& eigenvalues, double margin) {
  std::vector<std::complex<double>> bad;
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) {
    const auto l = eigenvalues(i);
    // Relative tolerance: a rigid-body zero eigenvalue computes as +-1e-16 |A|.
    if (l.real() >= -margin - 1e-12 * (1.0 + std::abs(l)) && l.imag() >= 0) bad.push_back(l);
  }
  if (bad.empty()) return;
  double largest = 0;
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i)
    largest = std::max(largest, std::abs(eigenvalues(i)));
  const double origin = 1e-8 * (1.0 + largest);
  int rigid = 0, oscillatory = 0, real = 0;
  for (const auto& l : bad) {
    if (std::abs(l) <= origin)
      ++rigid;
    else if (l.imag() > origin)
      ++oscillatory;
    else
      ++real;
  }
  std::ostringstream os;
  os << "the plant is not asymptotically stable, so the gust response has no stationary RMS: "
     << bad.size() << " eigenvalue(s) with Re >= " << (margin == 0.0 ? 0.0 : -margin) << ":";
  for (std::size_t k = 0; k < bad.size() && k < 8; ++k) {
    os << (k ? "," : "") << " " << bad[k].real() << (bad[k].imag() >= 0 ? "+" : "-")
       << std::abs(bad[k].imag()) << "j (" << natural_frequency_hz(bad[k]) << " Hz)";
  }
  if (bad.size() > 8) os << ", ...";
  if (oscillatory + real > 0) {
    os << ". The plant is unstable at this condition ("
       << (oscillatory > 0 && real > 0 ? "flutter and divergence"
           : oscillatory > 0           ? "flutter"
                                       : "divergence")
       << "): the RMS response is undefined; study a stable condition "
          "(lower airspeed or dynamic pressure) or close a stabilizing loop";
    if (rigid > 0) os << "; the " << rigid << " eigenvalue(s) at the origin are rigid-body modes";
  } else {
    os << ". These are rigid-body modes (eigenvalues at the origin): remove their states with "
          "--exclude-states, or stabilize the plant";
  }
  throw InputError(os.str());
}

}  // namespace ase
