#include "asekit/analysis/modes.hpp"

#include <algorithm>
#include <cmath>

#include "asekit/core/error.hpp"
#include "asekit/core/frequency_damping.hpp"
#include "asekit/io/number_format.hpp"

extern "C" void dgeev_(const char* jobvl, const char* jobvr, const int* n, double* a,
                       const int* lda, double* wr, double* wi, double* vl, const int* ldvl,
                       double* vr, const int* ldvr, double* work, const int* lwork, int* info);

namespace ase {

namespace {

/// Column j of a dgeev eigenvector matrix as a complex vector: real eigenvalues own one column,
/// a pair (wi[j] > 0) stores Re in column j and Im in column j + 1.
ComplexVector eigenvector(const Matrix& V, Eigen::Index j, bool complex_pair) {
  ComplexVector v(V.rows());
  for (Eigen::Index k = 0; k < V.rows(); ++k)
    v(k) = {V(k, j), complex_pair ? V(k, j + 1) : 0.0};
  return v;
}

void pick_dominant(Mode& m, const ModalOptions& opt) {
  std::vector<int> order(static_cast<size_t>(m.participation.size()));
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return m.participation(a) > m.participation(b); });
  const double largest = order.empty() ? 0.0 : m.participation(order.front());
  for (int k : order) {
    if (static_cast<int>(m.dominant.size()) >= opt.max_dominant) break;
    if (m.participation(k) < opt.dominant_fraction * largest || m.participation(k) == 0.0) break;
    m.dominant.push_back({k, m.participation(k)});
  }
}

Mode make_mode(std::complex<double> lambda, const ComplexVector& right, const ComplexVector& left,
               const ModalOptions& opt) {
  Mode m;
  m.eigenvalue = lambda;
  m.frequency_hz = natural_frequency_hz(lambda);
  m.damped_frequency_hz = damped_frequency_hz(lambda);
  m.damping = damping_ratio(lambda);
  // p_k = |conj(l_k) r_k| = |l_k| |r_k|; normalizing by the sum removes the scaling of both
  // vectors and the l^H r factor, which vanishes for (nearly) defective eigenvalues.
  m.participation = left.cwiseAbs().cwiseProduct(right.cwiseAbs());
  const double total = m.participation.sum();
  if (total > 0.0) m.participation /= total;
  pick_dominant(m, opt);
  if (opt.eigenvectors) m.right_vector = right;
  return m;
}

}  // namespace

ModalResult modal_analysis(const Matrix& A, const ModalOptions& options) {
  if (A.rows() != A.cols())
    throw DimensionError("modal_analysis: A is " + std::to_string(A.rows()) + " x " +
                         std::to_string(A.cols()) + ", expected a square matrix");
  require_finite(A, "A");
  ModalResult result;
  const int n = static_cast<int>(A.rows());
  if (n == 0) return result;
  Matrix a = A;  // dgeev overwrites its input
  Vector wr(n), wi(n);
  Matrix vl(n, n), vr(n, n);
  const char job = 'V';
  int info = 0, lwork = -1;
  double query = 0.0;
  dgeev_(&job, &job, &n, a.data(), &n, wr.data(), wi.data(), vl.data(), &n, vr.data(), &n, &query,
         &lwork, &info);
  lwork = std::max(1, static_cast<int>(query));
  std::vector<double> work(static_cast<size_t>(lwork));
  dgeev_(&job, &job, &n, a.data(), &n, wr.data(), wi.data(), vl.data(), &n, vr.data(), &n,
         work.data(), &lwork, &info);
  if (info != 0) {
    result.status = ModalResult::Status::no_convergence;
    result.message = info > 0 ? "modal_analysis: the QR algorithm did not converge (LAPACK dgeev "
                                "info " + std::to_string(info) + ")"
                              : "modal_analysis: dgeev rejected argument " + std::to_string(-info);
    return result;
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const bool pair = wi(j) != 0.0;
    if (wi(j) < 0.0) continue;  // the conjugate of the previous column's eigenvalue
    result.modes.push_back(make_mode({wr(j), wi(j)}, eigenvector(vr, j, pair),
                                     eigenvector(vl, j, pair), options));
  }
  std::stable_sort(result.modes.begin(), result.modes.end(), [](const Mode& x, const Mode& y) {
    if (x.frequency_hz != y.frequency_hz) return x.frequency_hz < y.frequency_hz;
    if (x.damping != y.damping) return x.damping < y.damping;
    return x.eigenvalue.real() < y.eigenvalue.real();
  });
  return result;
}

ModalResult modal_analysis(const StateSpace& sys, const ModalOptions& options) {
  return modal_analysis(sys.A(), options);
}

std::string dominant_states_text(const Mode& mode, const SignalList& states) {
  std::string text;
  for (const auto& d : mode.dominant) {
    if (d.state < 0 || d.state >= static_cast<int>(states.size()))
      throw DimensionError("dominant_states_text: state index " + std::to_string(d.state) +
                           " for a model with " + std::to_string(states.size()) + " states");
    const long percent = std::lround(100.0 * d.share);
    text += (text.empty() ? "" : "; ") + states[static_cast<size_t>(d.state)].name + " (" +
            std::to_string(percent) + "%)";
  }
  return text;
}

ResultTable mode_table(const ModalResult& result, const SignalList& states) {
  ResultTable t("modes", {{"mode", ""},
                          {"eigenvalue", "1/s"},
                          {"real", "1/s"},
                          {"imag", "1/s"},
                          {"freq_hz", "Hz"},
                          {"freq_damped_hz", "Hz"},
                          {"damping", ""},
                          {"dominant_states", ""}});
  for (std::size_t i = 0; i < result.modes.size(); ++i) {
    const Mode& m = result.modes[i];
    const std::complex<double> z = m.eigenvalue;
    std::string text = format_double(z.real());
    if (z.imag() != 0.0)
      text += (z.imag() > 0 ? "+" : "-") + format_double(std::abs(z.imag())) + "i";
    t.add_row({static_cast<long long>(i + 1), text, z.real(), z.imag(), m.frequency_hz,
               m.damped_frequency_hz, m.damping, dominant_states_text(m, states)});
  }
  return t;
}

ResultDocument modes_document(const StateSpace& sys, const std::string& source,
                              const ModalOptions& options) {
  const ModalResult r = modal_analysis(sys, options);
  if (!r.ok()) throw NumericalError(source + ": " + r.message);
  ResultDocument doc;
  doc.tool = "ase-modes";
  doc.metadata = {{"model", source},
                  {"states", std::to_string(sys.num_states())},
                  {"modes", std::to_string(r.modes.size())}};
  doc.tables.push_back(mode_table(r, sys.states()));
  return doc;
}

}  // namespace ase
