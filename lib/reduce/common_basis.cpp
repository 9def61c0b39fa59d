#include "asekit/reduce/common_basis.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <charconv>
#include <cstddef>
#include <limits>
#include <vector>

#include "asekit/core/error.hpp"
#include "asekit/linalg/slicot_gramian.hpp"
#include "asekit/reduce/balanced.hpp"
#include "asekit/reduce/balancing_projection.hpp"

extern "C" void dgeqrf_(const int* m, const int* n, double* a, const int* lda, double* tau,
                        double* work, const int* lwork, int* info);

namespace ase {

namespace {

std::string plant_name(std::size_t i) { return "plant " + std::to_string(i + 1); }

std::string number(double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

/// First name in which two signal lists differ, or "" when they agree.
std::string first_difference(const SignalList& a, const SignalList& b, const char* what) {
  if (a.size() != b.size())
    return std::to_string(b.size()) + " " + what + " (plant 1 has " + std::to_string(a.size()) +
           ")";
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].name != b[k].name)
      return std::string(what) + " " + std::to_string(k + 1) + " is '" + b[k].name +
             "' (plant 1: '" + a[k].name + "')";
  return {};
}

void check(const std::vector<StateSpace>& plants, const CommonBasisOptions& o) {
  if (plants.empty()) throw InputError("common-basis reduction: no plant given");
  const StateSpace& ref = plants.front();
  for (std::size_t i = 0; i < plants.size(); ++i) {
    const StateSpace& p = plants[i];
    if (p.num_inputs() + p.num_disturbances() == 0)
      throw InputError("common-basis reduction: " + plant_name(i) +
                       " has no inputs or disturbances selected");
    if (p.num_outputs() == 0)
      throw InputError("common-basis reduction: " + plant_name(i) + " has no outputs selected");
    for (auto [a, b, what] : {std::tuple{&ref.states(), &p.states(), "states"},
                              std::tuple{&ref.inputs(), &p.inputs(), "inputs"},
                              std::tuple{&ref.disturbances(), &p.disturbances(), "disturbances"},
                              std::tuple{&ref.outputs(), &p.outputs(), "outputs"}}) {
      const std::string d = first_difference(*a, *b, what);
      if (!d.empty())
        throw InputError("common-basis reduction: " + plant_name(i) +
                         " does not match plant 1: " + d +
                         "; every plant must have the same states (same coordinates), "
                         "inputs, disturbances and outputs");
    }
  }
  if (o.order.has_value() == o.tolerance.has_value())
    throw InputError("common-basis reduction: give either an order or a tolerance (found " +
                     std::string(o.order ? "both" : "neither") + ")");
  const int n = ref.num_states();
  if (o.order && (*o.order < 0 || *o.order > n))
    throw InputError("common-basis reduction: order " + std::to_string(*o.order) +
                     " is outside 0.." + std::to_string(n) + " (the number of states)");
  if (o.tolerance && !(*o.tolerance > 0.0))
    throw InputError("common-basis reduction: tolerance " + number(*o.tolerance) +
                     " must be positive");
  if (o.alpha && !(*o.alpha <= 0.0))
    throw InputError("common-basis reduction: alpha " + number(*o.alpha) +
                     " must be <= 0 (every pole must have Re(lambda) < alpha)");
}

Matrix inputs_of(const StateSpace& s) {
  Matrix Bw(s.num_states(), s.num_inputs() + s.num_disturbances());
  Bw << s.B(), s.G();
  return Bw;
}

/// Upper triangular n x n factor R of a tall Z = Q R (LAPACK DGEQRF, blocked): Z^T Z = R^T R.
Matrix r_factor(Matrix Z) {
  const int m = static_cast<int>(Z.rows()), n = static_cast<int>(Z.cols());
  std::vector<double> tau(static_cast<std::size_t>(std::max(1, n)));
  double query = 0.0;
  int lwork = -1, info = 0;
  dgeqrf_(&m, &n, Z.data(), &m, tau.data(), &query, &lwork, &info);
  lwork = std::max(1, static_cast<int>(query));
  std::vector<double> work(static_cast<std::size_t>(lwork));
  dgeqrf_(&m, &n, Z.data(), &m, tau.data(), work.data(), &lwork, &info);
  if (info != 0)
    throw NumericalError("common-basis reduction: DGEQRF INFO = " + std::to_string(info));
  return Z.topRows(n).triangularView<Eigen::Upper>();
}

}  // namespace

CommonBasisResult common_basis_reduce(const std::vector<StateSpace>& plants,
                                      const CommonBasisOptions& o) {
  check(plants, o);
  const int n = plants.front().num_states();
  const auto N = static_cast<Eigen::Index>(plants.size());
  // Stacked square-root factors in the plants' own coordinates: P_i = Fs_i^T Fs_i and
  // Q_i = Fr_i^T Fr_i with Fs_i = (U_i S_i)^T, Fr_i = R_i U_i^T (U_i orthogonal Schur vectors).
  Matrix Zs(N * n, n), Zr(N * n, n);
  for (Eigen::Index i = 0; i < N; ++i) {
    const StateSpace& p = plants[static_cast<std::size_t>(i)];
    const double alpha = o.alpha.value_or(default_alpha(p.A()));
    const auto split = tb01kd_unstable_first(p.A(), inputs_of(p), p.C(), alpha);
    if (!split.status.ok())
      throw NumericalError("common-basis reduction, " + plant_name(static_cast<std::size_t>(i)) +
                           ": " + split.status.message);
    if (split.num_unstable > 0)
      throw InputError("common-basis reduction: " + plant_name(static_cast<std::size_t>(i)) +
                       " has " + std::to_string(split.num_unstable) +
                       " poles with Re(lambda) >= alpha = " + number(alpha) +
                       "; a common basis needs stable plants (reduce an unstable plant on its "
                       "own: balanced truncation keeps its unstable part exactly)");
    const auto g = gramian_factors_schur(split.A, split.B, split.C);
    if (!g.status.ok())
      throw NumericalError("common-basis reduction, " + plant_name(static_cast<std::size_t>(i)) +
                           ": " + g.status.message);
    Zs.middleRows(i * n, n) = (split.U * g.S).transpose();
    Zr.middleRows(i * n, n) = g.R * split.U.transpose();
  }
  // P = Rs^T Rs = S S^T with S = Rs^T; Q = Rq^T Rq.
  const Matrix S = r_factor(std::move(Zs)).transpose(), R = r_factor(std::move(Zr));
  OrderSelection select;
  select.order = o.order;
  select.tolerance = o.tolerance;
  const BalancingProjection proj = balancing_projection(S, R, select, o.balancing);
  if (proj.order > proj.minimal_order)
    throw InputError("common-basis reduction: requested order " + std::to_string(proj.order) +
                     " is larger than the minimal order " + std::to_string(proj.minimal_order) +
                     " of the plants together (common Hankel singular values above n*eps*sigma_1)");

  CommonBasisResult out;
  out.V = proj.Tr;
  out.Wt = proj.Tl;
  out.hsv = proj.hsv;
  out.bound = 2.0 * proj.hsv.tail(n - proj.order).sum();
  out.bound_guaranteed = N == 1;
  const int r = proj.order;
  SignalList states = numbered_states("common", r, "");
  for (int k = 0; k < r; ++k)
    states[static_cast<std::size_t>(k)].description =
        "state of the common balanced basis of " + std::to_string(N) +
        " plants, common Hankel singular value " + number(proj.hsv(k));
  for (const StateSpace& p : plants) {
    ReductionResult red;
    red.method = "balanced-common";
    red.hsv = proj.hsv;
    red.bound = out.bound_guaranteed ? out.bound : std::numeric_limits<double>::quiet_NaN();
    red.alpha = o.alpha.value_or(default_alpha(p.A()));
    red.model = project(p, out.V, out.Wt, states);
    double max_re = -std::numeric_limits<double>::infinity();
    if (r > 0) {
      const Eigen::EigenSolver<Matrix> es(red.model.A(), false);
      max_re = es.eigenvalues().real().maxCoeff();
    }
    out.max_real_part.push_back(max_re);
    out.models.push_back(std::move(red));
  }
  return out;
}

}  // namespace ase
