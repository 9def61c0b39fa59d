#include "asekit/reduce/reduction_error.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "asekit/core/error.hpp"
#include "asekit/linalg/hinf_norm.hpp"
#include "asekit/linalg/slicot_reduction.hpp"

namespace ase {

namespace {

Matrix inputs_of(const StateSpace& s) {
  Matrix Bw(s.num_states(), s.num_inputs() + s.num_disturbances());
  Bw << s.B(), s.G();
  return Bw;
}
Matrix feedthrough_of(const StateSpace& s) {
  Matrix Dw(s.num_outputs(), s.num_inputs() + s.num_disturbances());
  Dw << s.D(), s.H();
  return Dw;
}

/// L-inf norm of (A1,B1,C1,D1) - (A2,B2,C2,D2) as one parallel model.
ReductionError difference_norm(const Matrix& A1, const Matrix& B1, const Matrix& C1,
                               const Matrix& D1, const Matrix& A2, const Matrix& B2,
                               const Matrix& C2, const Matrix& D2) {
  const auto n1 = A1.rows(), n2 = A2.rows();
  Matrix A = Matrix::Zero(n1 + n2, n1 + n2);
  A.topLeftCorner(n1, n1) = A1;
  A.bottomRightCorner(n2, n2) = A2;
  Matrix B(n1 + n2, B1.cols());
  B << B1, B2;
  Matrix C(C1.rows(), n1 + n2);
  C << C1, -C2;
  const auto r = linf_norm(A, B, C, D1 - D2);
  return {r.norm, r.peak_frequency, r.status.ok(), r.status.message};
}

void require_same_signals(const StateSpace& a, const StateSpace& b) {
  if (a.num_inputs() != b.num_inputs() || a.num_disturbances() != b.num_disturbances() ||
      a.num_outputs() != b.num_outputs())
    throw DimensionError(
        "reduction error: the reduced model has " + std::to_string(b.num_inputs()) + " inputs, " +
        std::to_string(b.num_disturbances()) + " disturbances, " + std::to_string(b.num_outputs()) +
        " outputs; the original " + std::to_string(a.num_inputs()) + ", " +
        std::to_string(a.num_disturbances()) + ", " + std::to_string(a.num_outputs()));
}

}  // namespace

ReductionError reduction_error(const StateSpace& full, const ReductionResult& red) {
  const StateSpace& r = red.model;
  require_same_signals(full, r);
  if (red.error_model) {
    const StateSpace& e = *red.error_model;
    const auto n = linf_norm(e.A(), inputs_of(e), e.C(), feedthrough_of(e));
    return {n.norm, n.peak_frequency, n.status.ok(), n.status.message};
  }
  if (red.method == "balanced" || red.method == "balanced-band" || red.method == "spa") {
    const auto split =
        tb01kd_unstable_first(full.A(), inputs_of(full), full.C(), red.alpha);
    if (!split.status.ok()) return {0.0, 0.0, false, split.status.message};
    const int nu = split.num_unstable, ns = full.num_states() - nu;
    const int ru = red.num_unstable, rs = r.num_states() - ru;
    const Matrix Br = inputs_of(r);
    return difference_norm(split.A.bottomRightCorner(ns, ns), split.B.bottomRows(ns),
                           split.C.rightCols(ns), feedthrough_of(full),
                           r.A().bottomRightCorner(rs, rs), Br.bottomRows(rs), r.C().rightCols(rs),
                           feedthrough_of(r));
  }
  return difference_norm(full.A(), inputs_of(full), full.C(), feedthrough_of(full), r.A(),
                         inputs_of(r), r.C(), feedthrough_of(r));
}

std::vector<FrequencyComparisonRow> compare_frequency_response(const StateSpace& full,
                                                               const StateSpace& reduced,
                                                               const std::vector<double>& freq_hz) {
  require_same_signals(full, reduced);
  std::vector<FrequencyComparisonRow> rows;
  rows.reserve(freq_hz.size());
  auto smax = [](const ComplexMatrix& m) {
    if (m.size() == 0) return 0.0;
    Eigen::JacobiSVD<ComplexMatrix> svd(m);
    return svd.singularValues()(0);
  };
  for (double f : freq_hz) {
    const double w = 2.0 * std::numbers::pi * f;
    const ComplexMatrix g = full.frequency_response(w), gr = reduced.frequency_response(w);
    rows.push_back({f, smax(g), smax(gr), smax(g - gr)});
  }
  return rows;
}

std::vector<double> log_frequencies(double f0, double f1, int n) {
  if (!(f0 > 0.0) || !(f1 > f0) || n < 2)
    throw InputError(
        "frequency grid: need 0 < f0 < f1 and n >= 2 (found f0 = " + std::to_string(f0) +
        ", f1 = " + std::to_string(f1) + ", n = " + std::to_string(n) + ")");
  std::vector<double> f(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    f[static_cast<size_t>(i)] = f0 * std::pow(f1 / f0, static_cast<double>(i) / (n - 1));
  return f;
}

}  // namespace ase
