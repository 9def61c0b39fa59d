#include "asekit/aeroelastic/pk_flutter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

namespace {

using Cplx = std::complex<double>;

struct PkContext {
  const ModalStructure& s;
  const GafTable& table;
  const PkOptions& o;
  int n;
};

/// Eigenvalues (Im >= 0 members) of the p-k matrix pencil frozen at reduced frequency k.
ComplexVector frozen_roots(const PkContext& c, const FlightCondition& fc, double k) {
  const double V = fc.velocity;
  const double b = c.table.semichord();
  const double kmin = std::max(c.table.k.front(), 1e-4);
  const double ke = std::clamp(k, kmin, std::max(kmin, c.table.k.back()));
  const ComplexMatrix Q = c.table.interpolate(ke, c.o.interpolation).leftCols(c.n);
  const double q = fc.dynamic_pressure();
  const Matrix Keff = c.s.K - q * Q.real();
  const Matrix Ceff = c.s.C - q * (b / V) * Q.imag() / ke;
  const Eigen::PartialPivLU<Matrix> lu(c.s.M);
  Matrix A = Matrix::Zero(2 * c.n, 2 * c.n);
  A.topRightCorner(c.n, c.n).setIdentity();
  A.bottomLeftCorner(c.n, c.n) = -lu.solve(Keff);
  A.bottomRightCorner(c.n, c.n) = -lu.solve(Ceff);
  return Eigen::EigenSolver<Matrix>(A, false).eigenvalues();
}

/// Converged root of one branch at V, starting from the estimate s0.
Cplx solve_branch(const PkContext& c, const FlightCondition& fc, Cplx s0) {
  const double V = fc.velocity;
  const double b = c.table.semichord();
  Cplx s = s0;
  for (int it = 0; it < c.o.max_iterations; ++it) {
    const double k = std::abs(s.imag()) * b / V;
    const ComplexVector r = frozen_roots(c, fc, k);
    Cplx best = r(0);
    double dist = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < r.size(); ++i) {
      if (r(i).imag() < 0.0) continue;
      const double d = std::abs(r(i) - s);
      if (d < dist) {
        dist = d;
        best = r(i);
      }
    }
    const double knew = best.imag() * b / V;
    s = best;
    if (std::abs(knew - k) <= c.o.tolerance * std::max(k, 1e-3)) return s;
  }
  throw NumericalError("p-k: no convergence at V = " + format_double(V) + " m/s near s = " +
                       format_double(s0.real()) + " + " + format_double(s0.imag()) + "i after " +
                       std::to_string(c.o.max_iterations) + " iterations");
}

/// Start of each branch: the uncoupled sqrt(K_jj / M_jj) of mode j for diagonal (modal) M and K
/// (branch j is mode j), otherwise the coupled in-vacuo frequencies in increasing order
/// (K v = omega^2 M v; e.g. the typical section's plunge and pitch coordinates).
Vector in_vacuo_frequencies(const ModalStructure& s) {
  const auto coupled = [](const Matrix& X) {
    const Matrix off = X - Matrix(X.diagonal().asDiagonal());
    return off.cwiseAbs().maxCoeff() > 1e-9 * X.diagonal().cwiseAbs().maxCoeff();
  };
  if (!coupled(s.M) && !coupled(s.K))
    return (s.K.diagonal().cwiseMax(0.0).array() / s.M.diagonal().array()).sqrt();
  const Matrix Ks = 0.5 * (s.K + s.K.transpose()), Ms = 0.5 * (s.M + s.M.transpose());
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(Ks, Ms, Eigen::EigenvaluesOnly);
  if (es.info() != Eigen::Success)
    throw InputError("p-k: the coupled mass matrix is not positive definite");
  return es.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // increasing
}

void add_crossing(FlutterSweep& out, const std::string& param, double value, Cplx lambda,
                  int branch, int direction, double omega_ref) {
  FlutterCrossing x;
  x.param = param;
  x.value = value;
  x.omega = std::abs(lambda.imag());
  x.branch = branch;
  x.direction = direction;
  x.kind = crossing_kind(x.omega, omega_ref);
  out.crossings.push_back(x);
}

void check_values(const ConditionSweep& w, const char* who) {
  const std::vector<double>& v = w.values;
  if (v.empty()) throw InputError(std::string(who) + ": no " + w.param + " values to sweep");
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]) || (w.param == "velocity" && !(v[i] > 0.0)) ||
        (i > 0 && !(v[i] > v[i - 1])))
      throw InputError(std::string(who) + ": " + w.param + " values must be increasing" +
                       (w.param == "velocity" ? " and > 0" : "") + " (found " +
                       format_double(v[i]) + " at position " + std::to_string(i + 1) + ")");
}

}  // namespace

static ConditionSweep velocity_sweep(double density, const std::vector<double>& velocities) {
  if (!(density > 0.0))
    throw InputError("flutter sweep: density " + format_double(density) + ", expected > 0");
  return {"velocity", velocities,
          [density](double V) { return FlightCondition::from_velocity_density(V, density); }};
}

FlutterSweep pk_flutter(const ModalStructure& s, const GafTable& table, double density,
                        const std::vector<double>& velocities, const PkOptions& o) {
  check_values({"velocity", velocities, {}}, "p-k");
  return pk_flutter(s, table, velocity_sweep(density, velocities), o);
}

FlutterSweep ss_flutter(const ModalStructure& s, const RationalFit& fit, double density,
                        const std::vector<double>& velocities, int threads) {
  check_values({"velocity", velocities, {}}, "state-space flutter");
  return ss_flutter(s, fit, velocity_sweep(density, velocities), threads);
}

FlutterSweep pk_flutter(const ModalStructure& s, const GafTable& table, const ConditionSweep& w,
                        const PkOptions& o) {
  check_values(w, "p-k");
  const std::vector<double>& velocities = w.values;
  if (table.num_modes() != s.num_modes())
    throw InputError("p-k: the GAF table has " + std::to_string(table.num_modes()) +
                     " modes, the structure " + std::to_string(s.num_modes()));
  const int n = s.num_modes();
  const PkContext c{s, table, o, n};
  std::vector<FlightCondition> fcs;
  for (double v : velocities) fcs.push_back(w.at(v));
  FlutterSweep out;
  out.param = w.param;
  out.parameters = velocities;
  out.branch_names = s.names;
  out.eigenvalues.resize(static_cast<Eigen::Index>(velocities.size()), n);
  double omega_ref = 0.0;
  const Vector omega0 = in_vacuo_frequencies(s);
  for (int j = 0; j < n; ++j) {
    const double wj = omega0(j);
    omega_ref = std::max(omega_ref, wj);
    Cplx est(0.0, wj);
    if (w.param != "velocity") {
      // Start every branch at low speed (from its in-vacuo root) and continue it in velocity
      // to the first condition: started near flutter, branches could meet on one root.
      const FlightCondition f0 = fcs.front();
      for (int step = 1; step <= 20; ++step)
        est = solve_branch(
            c, FlightCondition::from_velocity_density(f0.velocity * step / 20.0, f0.density), est);
    }
    for (std::size_t p = 0; p < velocities.size(); ++p) {
      est = solve_branch(c, fcs[p], est);
      out.eigenvalues(static_cast<Eigen::Index>(p), j) = est;
      if (o.checkpoint) o.checkpoint();
    }
  }
  for (int j = 0; j < n; ++j)
    for (std::size_t p = 1; p < velocities.size(); ++p) {
      const Cplx la = out.eigenvalues(static_cast<Eigen::Index>(p - 1), j);
      const Cplx lb = out.eigenvalues(static_cast<Eigen::Index>(p), j);
      if ((la.real() < 0.0) == (lb.real() < 0.0)) continue;
      // A neutral branch (a mode without aerodynamic coupling, e.g. Nastran's in-plane modes)
      // has Re = +-1e-17 rounding noise: no crossing.
      if (std::max(std::abs(la.real()), std::abs(lb.real())) <=
          1e-9 * std::max(std::abs(la), std::abs(lb)))
        continue;
      double va = velocities[p - 1], vb = velocities[p];
      Cplx sa = la, sm = la;
      for (int it = 0; it < o.max_bisections && vb - va > o.bisection_tolerance * vb; ++it) {
        const double vm = 0.5 * (va + vb);
        sm = solve_branch(c, w.at(vm), sa);
        if (o.checkpoint) o.checkpoint();
        if ((sm.real() < 0.0) == (la.real() < 0.0)) {
          va = vm;
          sa = sm;
        } else {
          vb = vm;
        }
      }
      add_crossing(out, w.param, 0.5 * (va + vb), sa, j, la.real() < 0.0 ? 1 : -1, omega_ref);
    }
  return out;
}

}  // namespace ase
