#include "asekit/aero/detail/table_interpolation.hpp"

#include <algorithm>

namespace ase::detail {
namespace {

// Index i with xs[i] <= x <= xs[i+1].
std::size_t bracket(const std::vector<double>& xs, double x) {
  auto it = std::upper_bound(xs.begin(), xs.end(), x);
  std::size_t i = it == xs.begin() ? 0 : static_cast<std::size_t>(it - xs.begin()) - 1;
  return std::min(i, xs.size() - 2);
}

// Second derivatives of the natural cubic spline, element by element (Thomas algorithm on the
// tridiagonal system h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1})).
std::vector<ComplexMatrix> spline_second_derivatives(const std::vector<double>& xs,
                                                     const std::vector<ComplexMatrix>& ys) {
  const std::size_t n = xs.size();
  std::vector<ComplexMatrix> m(n, ComplexMatrix::Zero(ys[0].rows(), ys[0].cols()));
  if (n < 3) return m;
  std::vector<double> diag(n, 1.0), upper(n, 0.0);
  std::vector<ComplexMatrix> rhs(n, m[0]);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = xs[i] - xs[i - 1], h1 = xs[i + 1] - xs[i];
    const double lower = h0;
    diag[i] = 2.0 * (h0 + h1);
    upper[i] = h1;
    rhs[i] = 6.0 * ((ys[i + 1] - ys[i]) / h1 - (ys[i] - ys[i - 1]) / h0);
    // Eliminate the sub-diagonal with the previous row (row 0 is M_0 = 0).
    const double f = lower / diag[i - 1];
    diag[i] -= f * upper[i - 1];
    rhs[i] -= f * rhs[i - 1];
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m[i] = (rhs[i] - upper[i] * m[i + 1]) / diag[i];
  }
  return m;
}

}  // namespace

ComplexMatrix interpolate_matrices(const std::vector<double>& xs,
                                   const std::vector<ComplexMatrix>& ys, double x,
                                   GafInterpolation method) {
  if (xs.size() == 1) return ys[0];
  const std::size_t i = bracket(xs, x);
  const double h = xs[i + 1] - xs[i];
  const double t = (x - xs[i]) / h;
  if (method == GafInterpolation::linear || xs.size() < 3) {
    return (1.0 - t) * ys[i] + t * ys[i + 1];
  }
  // The second derivatives are recomputed per call: tables are small (tens of k values) and
  // callers that sweep many points go through GafTable, which is cheap enough for p-k.
  const auto m = spline_second_derivatives(xs, ys);
  const double a = 1.0 - t;
  return a * ys[i] + t * ys[i + 1] +
         (h * h / 6.0) * ((a * a * a - a) * m[i] + (t * t * t - t) * m[i + 1]);
}

}  // namespace ase::detail
