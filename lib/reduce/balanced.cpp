#include "asekit/reduce/balanced.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "asekit/core/error.hpp"
#include "asekit/linalg/slicot_gramian.hpp"
#include "asekit/reduce/balancing_projection.hpp"
#include "asekit/reduce/frequency_limited.hpp"

namespace ase {

double default_alpha(const Matrix& A) {
  const double norm1 = A.size() ? A.cwiseAbs().colwise().sum().maxCoeff() : 0.0;
  return -100.0 * std::sqrt(std::numeric_limits<double>::epsilon() * std::max(1.0, norm1));
}

namespace {

/// Shortest round-trip text of a double (for state descriptions).
std::string format_number(double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

void check_options(const StateSpace& sys, const BalancedOptions& o) {
  if (sys.num_inputs() + sys.num_disturbances() == 0)
    throw InputError("model reduction: the model has no inputs or disturbances selected");
  if (sys.num_outputs() == 0)
    throw InputError("model reduction: the model has no outputs selected");
  if (o.order.has_value() == o.tolerance.has_value())
    throw InputError("model reduction: give either an order or a tolerance (found " +
                     std::string(o.order ? "both" : "neither") + ")");
  if (o.order && (*o.order < 0 || *o.order > sys.num_states()))
    throw InputError("model reduction: order " + std::to_string(*o.order) + " is outside 0.." +
                     std::to_string(sys.num_states()) + " (the number of states)");
  if (o.tolerance && !(*o.tolerance > 0.0))
    throw InputError("model reduction: tolerance " + std::to_string(*o.tolerance) +
                     " must be positive");
  if (o.band_rad_s && o.method == BalancedMethod::singular_perturbation)
    throw InputError(
        "model reduction: frequency-limited balancing (a band) applies to balanced "
        "truncation, not to SPA");
  if (o.band_rad_s && !((*o.band_rad_s)[0] >= 0.0 && (*o.band_rad_s)[1] > (*o.band_rad_s)[0]))
    throw InputError("model reduction: band [" + format_number((*o.band_rad_s)[0]) + ", " +
                     format_number((*o.band_rad_s)[1]) + "] rad/s; expected 0 <= w1 < w2");
  if (o.alpha && !(*o.alpha <= 0.0))
    throw InputError("model reduction: alpha " + std::to_string(*o.alpha) +
                     " must be <= 0 (the stable part has Re(lambda) < alpha)");
}

/// Balanced truncation: TB01KD split, SB03OU Gramian factors of the stable part, the
/// balancing projection (DGESDD), and the exact part appended unchanged. Same algorithm as
/// SLICOT AB09MD / AB09AX (the unit tests compare the two), restructured for speed: the
/// controllability factor from the untransposed SB03OU solve, R S by DTRMM, the SVD by
/// divide and conquer (docs/reduce.md, "Benchmark").
Ab09Result truncate(const StateSpace& sys, const Matrix& Bw, const BalancedOptions& o,
                            double alpha) {
  Matrix A = sys.A(), B = Bw, C = sys.C();
  if (o.equilibrate) tb01id_scale(A, B, C);
  const auto split = tb01kd_unstable_first(A, B, C, alpha);
  if (!split.status.ok()) throw NumericalError("model reduction: " + split.status.message);
  const int n = sys.num_states(), nu = split.num_unstable, ns = n - nu;
  Ab09Result r;
  r.num_unstable = nu;
  if (o.order && *o.order < nu) {
    r.order = *o.order;
    r.status.iwarn = 2;
    return r;
  }
  const Matrix As = split.A.bottomRightCorner(ns, ns), Bs = split.B.bottomRows(ns),
               Cs = split.C.rightCols(ns);
  auto g = gramian_factors_schur(As, Bs, Cs);
  if (!g.status.ok()) throw NumericalError("model reduction: " + g.status.message);
  if (o.band_rad_s) band_limited_factors(As, (*o.band_rad_s)[0], (*o.band_rad_s)[1], g.S, g.R);
  OrderSelection select;
  if (o.order)
    select.order = *o.order - nu;
  else
    select.tolerance = o.tolerance;
  const BalancingProjection p = balancing_projection(g.S, g.R, select, o.balancing);
  r.hsv = p.hsv;
  if (p.order > p.minimal_order) {
    r.order = nu + p.minimal_order;
    r.status.iwarn = 1;
    return r;
  }
  const int rs = p.order;
  r.order = nu + rs;
  r.A = Matrix::Zero(r.order, r.order);
  r.A.topLeftCorner(nu, nu) = split.A.topLeftCorner(nu, nu);
  r.A.bottomRightCorner(rs, rs) = p.Tl * As * p.Tr;
  r.B.resize(r.order, Bw.cols());
  r.B << split.B.topRows(nu), p.Tl * Bs;
  r.C.resize(C.rows(), r.order);
  r.C << split.C.leftCols(nu), Cs * p.Tr;
  return r;
}

}  // namespace

ReductionResult balanced_reduce(const StateSpace& sys, const BalancedOptions& o) {
  check_options(sys, o);
  const int n = sys.num_states();
  Matrix Bw(n, sys.num_inputs() + sys.num_disturbances());
  Bw << sys.B(), sys.G();
  Matrix Dw(sys.num_outputs(), Bw.cols());
  Dw << sys.D(), sys.H();

  const double alpha = o.alpha.value_or(default_alpha(sys.A()));
  const bool spa = o.method == BalancedMethod::singular_perturbation;
  Ab09Result r;
  int requested = o.order.value_or(0);
  if (spa) {
    Ab09Request req;
    req.balancing = o.balancing;
    req.equilibrate = o.equilibrate;
    req.fixed_order = o.order.has_value();
    req.order = requested;
    req.tol1 = o.tolerance.value_or(0.0);
    req.alpha = alpha;
    r = ab09nd(sys.A(), Bw, sys.C(), Dw, req);
    if (!r.status.ok()) throw NumericalError("model reduction: " + r.status.message);
  } else {
    r = truncate(sys, Bw, o, alpha);
    r.D = Dw;
  }
  if (r.status.iwarn == 1)
    throw InputError("model reduction: requested order " + std::to_string(requested) +
                     " is larger than the minimal order " + std::to_string(r.order) +
                     " of the model (" + std::to_string(r.num_unstable) +
                     " unstable poles + the Hankel singular values above ns*eps*sigma_1)");
  if (r.status.iwarn == 2)
    throw InputError("model reduction: requested order " + std::to_string(requested) +
                     " is smaller than the " + std::to_string(r.num_unstable) +
                     " poles with Re(lambda) >= alpha = " + std::to_string(alpha) +
                     " that are kept exactly; ask for at least that order or lower alpha");

  ReductionResult out;
  out.method = spa ? "spa" : o.band_rad_s ? "balanced-band" : "balanced";
  out.hsv = r.hsv;
  out.num_unstable = r.num_unstable;
  out.alpha = alpha;
  const int kept_stable = r.order - r.num_unstable;
  double tail = 0.0;
  for (Eigen::Index k = kept_stable; k < r.hsv.size(); ++k) tail += r.hsv(k);
  out.bound = o.band_rad_s ? std::numeric_limits<double>::quiet_NaN() : 2.0 * tail;

  SignalList states =
      numbered_states("unstable", r.num_unstable, "exact part: poles with Re(lambda) >= alpha");
  for (int k = 0; k < kept_stable; ++k) {
    Signal s;
    s.name = "hsv" + std::to_string(k + 1);
    s.description = std::string(o.band_rad_s ? "frequency-limited balanced state, band Hankel "
                                               "singular value "
                                             : "balanced state, Hankel singular value ") +
                    format_number(r.hsv(k));
    s.derivative_order = 1;
    states.push_back(s);
  }
  out.model = with_signals_of(sys, r.A, r.B, r.C, r.D, std::move(states));
  return out;
}

}  // namespace ase
