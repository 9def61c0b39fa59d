#include "asekit/structure/modal_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "asekit/core/error.hpp"
#include "asekit/core/finite_result.hpp"
#include "asekit/core/frequency_damping.hpp"
#include "asekit/structure/symmetric_eigen.hpp"

extern "C" void dgeev_(const char* jobvl, const char* jobvr, const int* n, double* a,
                       const int* lda, double* wr, double* wi, double* vl, const int* ldvl,
                       double* vr, const int* ldvr, double* work, const int* lwork, int* info);

namespace ase {
namespace {

int field_of(DofKind k) {
  switch (k) {
    case DofKind::axial: return 0;
    case DofKind::lag: case DofKind::lag_slope: return 1;
    case DofKind::flap: case DofKind::flap_slope: return 2;
    case DofKind::torsion: return 3;
  }
  return 0;
}

// Kinetic-energy fractions per field from the field-diagonal blocks of M, and the type name.
void classify(BeamMode& mode, const SparseMatrix& M, const std::vector<DofKind>& kinds,
              double threshold) {
  static const char* names[] = {"axial", "lag", "flap", "torsion"};
  if (kinds.empty()) {
    mode.type = "-";
    return;
  }
  std::array<double, 4> e{0, 0, 0, 0};
  for (int c = 0; c < M.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(M, c); it; ++it) {
      const int fi = field_of(kinds[static_cast<std::size_t>(it.row())]);
      if (fi != field_of(kinds[static_cast<std::size_t>(c)])) continue;
      e[static_cast<std::size_t>(fi)] +=
          std::real(std::conj(mode.shape(it.row())) * it.value() * mode.shape(c));
    }
  double sum = 0;
  for (double& v : e) sum += (v = std::max(v, 0.0));
  if (sum > 0)
    for (double& v : e) v /= sum;
  mode.participation = e;
  const auto best = std::max_element(e.begin(), e.end());
  mode.type = *best >= threshold ? names[best - e.begin()] : "coupled";
}

// Quadratic problem (lambda^2 M + lambda G + K) x = 0 in companion form, dense.
std::vector<BeamMode> quadratic_modes(const Matrix& M, const Matrix& G, const Matrix& K) {
  const int n = static_cast<int>(M.rows()), n2 = 2 * n;
  const Eigen::LLT<Matrix> llt(M);
  if (llt.info() != Eigen::Success)
    throw NumericalError("quadratic eigenanalysis: the mass matrix is not positive definite");
  Matrix A = Matrix::Zero(n2, n2);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -llt.solve(K);
  A.bottomRightCorner(n, n) = -llt.solve(G);
  Vector wr(n2), wi(n2);
  Matrix vr(n2, n2);
  int lwork = -1, info = 0, one = 1;
  double wq = 0, dummy = 0;
  dgeev_("N", "V", &n2, A.data(), &n2, wr.data(), wi.data(), &dummy, &one, vr.data(), &n2, &wq,
         &lwork, &info);
  lwork = static_cast<int>(wq);
  std::vector<double> work(static_cast<std::size_t>(std::max(1, lwork)));
  dgeev_("N", "V", &n2, A.data(), &n2, wr.data(), wi.data(), &dummy, &one, vr.data(), &n2,
         work.data(), &lwork, &info);
  if (info != 0)
    throw NumericalError("quadratic eigenanalysis failed (LAPACK dgeev info " +
                         std::to_string(info) + ")");
  std::vector<BeamMode> modes;
  for (int j = 0; j < n2; ++j) {
    const std::complex<double> lam(wr(j), wi(j));
    ComplexVector x(n);
    if (wi(j) > 0) {
      for (int i = 0; i < n; ++i) x(i) = {vr(i, j), vr(i, j + 1)};
    } else if (wi(j) == 0) {
      for (int i = 0; i < n; ++i) x(i) = vr(i, j);
    } else {
      continue;  // conjugate of the previous column
    }
    BeamMode m;
    m.eigenvalue = lam;
    m.frequency = std::abs(lam);
    m.damping = damping_ratio(lam);
    if (std::abs(m.damping) < 1e-10) m.damping = 0;  // round-off of a conservative system
    m.shape = x;
    modes.push_back(std::move(m));
  }
  // A real pair +-a (static divergence of a conservative system) appears twice; keep +a.
  std::vector<BeamMode> out;
  for (auto& m : modes) {
    if (m.eigenvalue.imag() == 0 && m.eigenvalue.real() < 0) {
      const bool twin = std::any_of(modes.begin(), modes.end(), [&](const BeamMode& o) {
        return o.eigenvalue.imag() == 0 &&
               std::abs(o.eigenvalue.real() + m.eigenvalue.real()) <=
                   1e-8 * std::abs(m.eigenvalue.real());
      });
      if (twin) continue;
    }
    out.push_back(std::move(m));
  }
  std::sort(out.begin(), out.end(),
            [](const BeamMode& a, const BeamMode& b) { return a.frequency < b.frequency; });
  return out;
}

// Degenerate clusters (isotropic beams: equal flap and lag frequencies) have arbitrary bases;
// rotate each cluster so that its vectors diagonalize (flap energy - lag energy), which makes
// them pure flap and pure lag when the fields decouple.
void align_clusters(SymmetricModes& s, const SparseMatrix& M, const std::vector<DofKind>& kinds) {
  if (kinds.empty()) return;
  const int m = static_cast<int>(s.lambda.size());
  Vector sign = Vector::Zero(M.rows());
  for (int i = 0; i < M.rows(); ++i) {
    const int f = field_of(kinds[static_cast<std::size_t>(i)]);
    sign(i) = f == 2 ? 1.0 : f == 1 ? -1.0 : 0.0;
  }
  for (int a = 0; a < m;) {
    int b = a + 1;
    while (b < m && std::abs(s.lambda(b) - s.lambda(a)) <= 1e-8 * std::max(std::abs(s.lambda(a)), 1e-12)) ++b;
    if (b - a > 1) {
      const Matrix V = s.vectors.middleCols(a, b - a);
      // Field-diagonal energy difference, block by block.
      Matrix E = Matrix::Zero(b - a, b - a);
      for (int c = 0; c < M.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(M, c); it; ++it) {
          if (field_of(kinds[static_cast<std::size_t>(it.row())]) != field_of(kinds[static_cast<std::size_t>(c)])) continue;
          E += sign(c) * it.value() * V.row(it.row()).transpose() * V.row(c);
        }
      Eigen::SelfAdjointEigenSolver<Matrix> es(0.5 * (E + E.transpose()));
      s.vectors.middleCols(a, b - a) = V * es.eigenvectors();
    }
    a = b;
  }
}

std::vector<BeamMode> from_symmetric(const SymmetricModes& s) {
  std::vector<BeamMode> out;
  for (int i = 0; i < s.lambda.size(); ++i) {
    BeamMode m;
    const double l = s.lambda(i);
    m.frequency = std::sqrt(std::abs(l));
    m.damping = l < 0 ? -1.0 : 0.0;
    m.eigenvalue = l >= 0 ? std::complex<double>(0, m.frequency) : std::complex<double>(m.frequency, 0);
    m.shape = s.vectors.col(i).cast<std::complex<double>>();
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

BeamModalResult compute_modes(const SparseMatrix& M, const SparseMatrix& G, const SparseMatrix& K,
                          const std::vector<DofKind>& kinds, const ModeOptions& o) {
  const int n = static_cast<int>(M.rows());
  if (M.cols() != n || K.rows() != n || K.cols() != n || (G.size() > 0 && (G.rows() != n || G.cols() != n)))
    throw DimensionError("compute_modes: M, G and K must be square of one size (M is " +
                         std::to_string(M.rows()) + "x" + std::to_string(M.cols()) + ", K is " +
                         std::to_string(K.rows()) + "x" + std::to_string(K.cols()) + ")");
  if (!kinds.empty() && static_cast<int>(kinds.size()) != n)
    throw DimensionError("compute_modes: " + std::to_string(kinds.size()) + " DOF kinds for " +
                         std::to_string(n) + " DOFs");
  if (o.count < 1) throw InputError("modes: count " + std::to_string(o.count) + "; expected >= 1");
  bool has_g = false;
  if (o.gyroscopic)
    for (int c = 0; c < G.outerSize() && !has_g; ++c)
      for (SparseMatrix::InnerIterator it(G, c); it; ++it)
        if (it.value() != 0) has_g = true;
  const bool sparse = o.method == EigenMethod::sparse ||
                      (o.method == EigenMethod::automatic && n > o.sparse_threshold);
  BeamModalResult r;
  const int count = std::min(o.count, n);
  if (!sparse) {
    r.method = "dense-lapack";
    if (has_g) {
      r.method += "+quadratic";
      r.modes = quadratic_modes(Matrix(M), Matrix(G), Matrix(K));
    } else {
      SymmetricModes sm = lowest_modes_dense(Matrix(M), Matrix(K), count);
      align_clusters(sm, M, kinds);
      r.modes = from_symmetric(sm);
    }
  } else {
    r.method = "sparse-lanczos-cholmod";
    const int nb = std::min(n - 1, has_g ? count + o.basis_extra : count);
    // Shift 0 when K factors (a held structure: best separation of the lowest modes);
    // otherwise slightly below zero so rigid-body modes (K singular) factor too.
    SymmetricModes s;
    try {
      s = lowest_modes_sparse(M, K, nb, 0.0);
    } catch (const NumericalError&) {
      const double scale = K.diagonal().cwiseAbs().maxCoeff() /
                           std::max(M.diagonal().cwiseAbs().maxCoeff(), 1e-300);
      s = lowest_modes_sparse(M, K, nb, -1e-9 * scale);
    }
    if (!has_g) align_clusters(s, M, kinds);
    if (has_g) {
      r.method += "+projected-quadratic";
      const Matrix& P = s.vectors;
      const Matrix Mr = P.transpose() * (M * P), Kr = P.transpose() * (K * P);
      const Matrix Gr = P.transpose() * (G * P);
      auto modes = quadratic_modes(0.5 * (Mr + Mr.transpose()), Gr, 0.5 * (Kr + Kr.transpose()));
      for (auto& m : modes) m.shape = P.cast<std::complex<double>>() * m.shape;
      r.modes = std::move(modes);
    } else {
      r.modes = from_symmetric(s);
    }
  }
  if (static_cast<int>(r.modes.size()) > count) r.modes.resize(static_cast<std::size_t>(count));
  // Rigid-body threshold: |lambda| below 1e-10 of the largest diagonal ratio K_ii / M_ii (the
  // round-off level of the eigensolvers), whatever its sign.
  double kd = 0, md = 0;
  for (int i = 0; i < n; ++i) {
    kd = std::max(kd, std::abs(K.coeff(i, i)));
    md = std::max(md, std::abs(M.coeff(i, i)));
  }
  const double rigid_freq = std::sqrt(1e-10 * kd / std::max(md, 1e-300));
  int rigid = 0;
  for (auto& m : r.modes) {
    // Normalize: unit M-norm, largest entry real positive (stable signs for tracking).
    const double nm = std::sqrt(std::max(std::real(m.shape.dot(M * m.shape)), 1e-300));
    m.shape /= nm;
    Eigen::Index imax = 0;
    m.shape.cwiseAbs().maxCoeff(&imax);
    m.shape *= std::abs(m.shape(imax)) / m.shape(imax);
    // A (nearly) singular mass matrix gives infinite eigenvalues or shapes: stop here rather
    // than write NaN frequencies (docs/reliability.md).
    const std::string which = "mode " + std::to_string(&m - r.modes.data() + 1);
    require_finite_result(m.eigenvalue, "modal analysis (" + r.method + ")",
                          "eigenvalue of " + which);
    require_finite_result(ComplexMatrix(m.shape), "modal analysis (" + r.method + ")",
                          "shape of " + which);
    classify(m, M, kinds, o.type_threshold);
    if (m.frequency <= rigid_freq) {
      m.type = "rigid";
      m.damping = 0;
      ++rigid;
    }
  }
  if (rigid > 0)
    r.warnings.push_back(std::to_string(rigid) +
                         " rigid-body (zero-frequency) mode(s): the model is not held; if a clamp "
                         "was intended set 'root: clamped' or add springs");
  return r;
}

BeamModalResult compute_modes(const BeamMatrices& b, double omega, const ModeOptions& o) {
  const SteadyRotation st = b.steady(omega);
  std::vector<DofKind> kinds;
  for (const auto& d : b.dofs) kinds.push_back(d.kind);
  BeamModalResult r;
  try {
    r = compute_modes(st.M, st.G, st.K, kinds, o);
  } catch (const NumericalError& e) {
    throw NumericalError("beam '" + b.name + "': " + e.what());
  }
  for (auto& w : r.warnings) w = "beam '" + b.name + "': " + w;
  return r;
}

}  // namespace ase
