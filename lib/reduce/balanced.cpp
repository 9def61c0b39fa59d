#include "reduce/balanced.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "core/error.hpp"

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
    throw InputError("model reduction: order " + std::to_string(*o.order) +
                     " is outside 0.." + std::to_string(sys.num_states()) +
                     " (the number of states)");
  if (o.tolerance && !(*o.tolerance > 0.0))
    throw InputError("model reduction: tolerance " + std::to_string(*o.tolerance) +
                     " must be positive");
  if (o.alpha && !(*o.alpha <= 0.0))
    throw InputError("model reduction: alpha " + std::to_string(*o.alpha) +
                     " must be <= 0 (the stable part has Re(lambda) < alpha)");
}

}  // namespace

ReductionResult balanced_reduce(const StateSpace& sys, const BalancedOptions& o) {
  check_options(sys, o);
  const int n = sys.num_states();
  Matrix Bw(n, sys.num_inputs() + sys.num_disturbances());
  Bw << sys.B(), sys.G();
  Matrix Dw(sys.num_outputs(), Bw.cols());
  Dw << sys.D(), sys.H();

  slicot::Ab09Request req;
  req.balancing = o.balancing;
  req.equilibrate = o.equilibrate;
  req.fixed_order = o.order.has_value();
  req.order = o.order.value_or(0);
  req.tol1 = o.tolerance.value_or(0.0);
  req.alpha = o.alpha.value_or(default_alpha(sys.A()));
  const bool spa = o.method == BalancedMethod::singular_perturbation;
  slicot::Ab09Result r = spa ? slicot::ab09nd(sys.A(), Bw, sys.C(), Dw, req)
                             : slicot::ab09md(sys.A(), Bw, sys.C(), req);
  if (!r.status.ok()) throw NumericalError("model reduction: " + r.status.message);
  if (!spa) r.D = Dw;
  if (r.status.iwarn == 1)
    throw InputError("model reduction: requested order " + std::to_string(req.order) +
                     " is larger than the minimal order " + std::to_string(r.order) +
                     " of the model (" + std::to_string(r.num_unstable) +
                     " unstable poles + the Hankel singular values above ns*eps*sigma_1)");
  if (r.status.iwarn == 2)
    throw InputError("model reduction: requested order " + std::to_string(req.order) +
                     " is smaller than the " + std::to_string(r.num_unstable) +
                     " poles with Re(lambda) >= alpha = " + std::to_string(req.alpha) +
                     " that are kept exactly; ask for at least that order or lower alpha");

  ReductionResult out;
  out.method = spa ? "spa" : "balanced";
  out.hsv = r.hsv;
  out.num_unstable = r.num_unstable;
  out.alpha = req.alpha;
  const int kept_stable = r.order - r.num_unstable;
  double tail = 0.0;
  for (Eigen::Index k = kept_stable; k < r.hsv.size(); ++k) tail += r.hsv(k);
  out.bound = 2.0 * tail;

  SignalList states = numbered_states("unstable", r.num_unstable,
                                      "exact part: poles with Re(lambda) >= alpha");
  for (int k = 0; k < kept_stable; ++k) {
    Signal s;
    s.name = "hsv" + std::to_string(k + 1);
    s.description = "balanced state, Hankel singular value " + format_number(r.hsv(k));
    s.derivative_order = 1;
    states.push_back(s);
  }
  out.model = with_signals_of(sys, r.A, r.B, r.C, r.D, std::move(states));
  return out;
}

}  // namespace ase
