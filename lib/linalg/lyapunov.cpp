#include "asekit/linalg/lyapunov.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "asekit/core/error.hpp"
#include "asekit/core/finite_result.hpp"
#include "asekit/core/state_space.hpp"

extern "C" {
// SLICOT SB03MD (column-major; hidden Fortran string lengths at the end).
void sb03md_(const char* dico, const char* job, const char* fact, const char* trana, const int* n,
             double* a, const int* lda, double* u, const int* ldu, double* c, const int* ldc,
             double* scale, double* sep, double* ferr, double* wr, double* wi, int* iwork,
             double* dwork, const int* ldwork, int* info, std::size_t, std::size_t, std::size_t,
             std::size_t);
void sb03my_(const char* trana, const int* n, const double* a, const int* lda, double* c,
             const int* ldc, double* scale, int* info, std::size_t);
void dgees_(const char* jobvs, const char* sort, int (*select)(const double*, const double*),
            const int* n, double* a, const int* lda, int* sdim, double* wr, double* wi, double* vs,
            const int* ldvs, double* work, const int* lwork, int* bwork, int* info, std::size_t,
            std::size_t);
void dtrmm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb, std::size_t, std::size_t, std::size_t, std::size_t);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc, std::size_t, std::size_t);
}

namespace ase {

namespace {
// X / scale, symmetrized in place (SLICOT returns scale * X; no n^2 temporaries).
void unscale_symmetric(Eigen::MatrixXd& x, double scale) {
  const double inv_scale = 1.0 / scale;
  const auto n = x.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < j; ++i) x(i, j) = x(j, i) = 0.5 * inv_scale * (x(i, j) + x(j, i));
    x(j, j) *= inv_scale;
  }
}
}  // namespace

std::string_view to_string(LyapunovStatus s) {
  switch (s) {
    case LyapunovStatus::ok:
      return "ok";
    case LyapunovStatus::perturbed:
      return "perturbed (A has eigenvalues lambda_i + lambda_j ~ 0)";
    case LyapunovStatus::schur_failed:
      return "Schur decomposition did not converge";
  }
  return "unknown";
}

LyapunovResult solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q, LyapunovForm form,
                              TimeBase time, const LyapunovOptions& options) {
  if (A.rows() != A.cols())
    throw DimensionError("solve_lyapunov: A is " + std::to_string(A.rows()) + "x" +
                         std::to_string(A.cols()) + ", expected a square matrix");
  if (Q.rows() != A.rows() || Q.cols() != A.rows())
    throw DimensionError("solve_lyapunov: Q is " + std::to_string(Q.rows()) + "x" +
                         std::to_string(Q.cols()) + ", expected " + std::to_string(A.rows()) + "x" +
                         std::to_string(A.rows()) + " like A");
  require_finite(A, "A");
  require_finite(Q, "Q");

  LyapunovResult r;
  const int n = static_cast<int>(A.rows());
  if (n == 0) {
    r.X.resize(0, 0);
    return r;
  }
  // SB03MD solves op(A)^T X + X op(A) = scale C (or op(A)^T X op(A) - X = scale C), C = -Q.
  const char dico = time == TimeBase::continuous ? 'C' : 'D';
  const char job = options.estimate_separation ? 'B' : 'X';
  const char fact = 'N';
  // The controllability form A X + X A^T = -Q is op(B)^T X + X op(B) with B = A^T and
  // TRANA = 'N': SB03MD's triangular solve and back-transformation then run column-oriented,
  // 1.5x less CPU time at n = 1000 than op(A) = A^T (TRANA = 'T') on the same A (one OpenBLAS
  // thread; little difference at n = 400; docs/benchmarks.md). Same solution and eigenvalues.
  const char trana = 'N';
  Eigen::MatrixXd schur =
      form == LyapunovForm::controllability ? Eigen::MatrixXd(A.transpose()) : A;
  Eigen::MatrixXd u(n, n);
  Eigen::MatrixXd c = -0.5 * (Q + Q.transpose());
  std::vector<double> wr(n), wi(n);
  std::vector<int> iwork(options.estimate_separation ? static_cast<std::size_t>(n) * n : 1);
  // SB03MD minimum with FACT = 'N': max(n^2, 3n) for JOB = 'X' (Octave's lyap gives just that),
  // 2 n^2 (+ 2 n discrete) with the separation estimate; the extra 64 n lets DGEES block. Not
  // zero-filled: SB03MD only writes it (at n = 1000 the 16 MB memset and page faults of the earlier
  // 2 n^2 zeroed buffer cost ~0.1 s).
  const bool small_work = !options.estimate_separation;
  const int ldwork = std::max(1, (small_work ? n * n : 2 * n * n + 2 * n) + 64 * n);
  const std::unique_ptr<double[]> dwork(new double[static_cast<std::size_t>(ldwork)]);
  double sep = -1, ferr = -1;
  int info = 0;
  sb03md_(&dico, &job, &fact, &trana, &n, schur.data(), &n, u.data(), &n, c.data(), &n, &r.scale,
          &sep, &ferr, wr.data(), wi.data(), iwork.data(), dwork.get(), &ldwork, &info, 1, 1, 1, 1);
  if (info < 0)
    throw Error("solve_lyapunov: SB03MD rejected argument " + std::to_string(-info) +
                " (internal error)");
  r.eigenvalues.resize(n);
  for (int i = 0; i < n; ++i)
    r.eigenvalues(i) = {wr[static_cast<std::size_t>(i)], wi[static_cast<std::size_t>(i)]};
  if (info > 0 && info <= n) {
    r.status = LyapunovStatus::schur_failed;
    r.X = Eigen::MatrixXd::Constant(n, n, std::nan(""));
    return r;
  }
  if (info == n + 1) r.status = LyapunovStatus::perturbed;
  unscale_symmetric(c, r.scale);
  // SLICOT keeps scale * X finite; X itself overflows for a nearly singular op(A) with a large Q.
  require_finite_result(c, "Lyapunov solve (SB03MD, scale " + std::to_string(r.scale) + ")", "X");
  r.X = std::move(c);
  if (options.estimate_separation) {
    r.separation = sep;
    r.forward_error = ferr;
  }
  const Eigen::MatrixXd& X = r.X;
  Eigen::MatrixXd res;
  // X is symmetric, so X A^T = (A X)^T: one product instead of two (the residual is a third of
  // the cost of the solve otherwise).
  if (time == TimeBase::continuous) {
    // op(A) X by BLAS dgemm (Eigen's own product kernel is about 2x slower at n = 1000).
    Eigen::MatrixXd AX(n, n);
    const char ta = form == LyapunovForm::controllability ? 'N' : 'T', tb = 'N';
    const double one = 1.0, zero = 0.0;
    dgemm_(&ta, &tb, &n, &n, &n, &one, A.data(), &n, X.data(), &n, &zero, AX.data(), &n, 1, 1);
    res = AX + AX.transpose() + Q;
  } else {
    res = form == LyapunovForm::controllability ? Eigen::MatrixXd(A * X * A.transpose() - X + Q)
                                                : Eigen::MatrixXd(A.transpose() * X * A - X + Q);
  }
  const double an = A.norm(), xn = X.norm();
  const double denom = (time == TimeBase::continuous ? 2 * an * xn : (an * an + 1) * xn) + Q.norm();
  r.residual = denom > 0 ? res.norm() / denom : res.norm();
  return r;
}

OutputCovarianceResult output_covariance(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                         const Eigen::MatrixXd& C) {
  if (A.rows() != A.cols())
    throw DimensionError("output_covariance: A is " + std::to_string(A.rows()) + "x" +
                         std::to_string(A.cols()) + ", expected a square matrix");
  if (B.rows() != A.rows() || C.cols() != A.rows())
    throw DimensionError("output_covariance: B has " + std::to_string(B.rows()) + " rows and C " +
                         std::to_string(C.cols()) + " columns, expected " +
                         std::to_string(A.rows()) + " like A");
  require_finite(A, "A");
  require_finite(B, "B");
  require_finite(C, "C");
  OutputCovarianceResult r;
  const int n = static_cast<int>(A.rows());
  r.P = Eigen::MatrixXd::Zero(C.rows(), C.rows());
  if (n == 0) return r;
  // Schur form of A^T (TRANA = 'N' below: the column-oriented solve, as in solve_lyapunov).
  Eigen::MatrixXd S = A.transpose(), V(n, n);
  Eigen::VectorXd wr(n), wi(n);
  int sdim = 0, info = 0, lwork = -1;
  double query = 0.0;
  const char jobvs = 'V', sort = 'N';
  dgees_(&jobvs, &sort, nullptr, &n, S.data(), &n, &sdim, wr.data(), wi.data(), V.data(), &n,
         &query, &lwork, nullptr, &info, 1, 1);
  lwork = std::max(static_cast<int>(query), 3 * n);
  const std::unique_ptr<double[]> work(new double[static_cast<std::size_t>(lwork)]);
  dgees_(&jobvs, &sort, nullptr, &n, S.data(), &n, &sdim, wr.data(), wi.data(), V.data(), &n,
         work.get(), &lwork, nullptr, &info, 1, 1);
  if (info < 0) throw Error("output_covariance: DGEES argument " + std::to_string(-info));
  r.eigenvalues.resize(n);
  for (int i = 0; i < n; ++i) r.eigenvalues(i) = {wr(i), wi(i)};
  if (info > 0) {
    r.status = LyapunovStatus::schur_failed;
    r.P.setConstant(std::nan(""));
    return r;
  }
  // A X + X A^T = V (S^T Y + Y S) V^T with X = V Y V^T.
  const Eigen::MatrixXd b = V.transpose() * B;
  const Eigen::MatrixXd bb = b * b.transpose();
  Eigen::MatrixXd Y = -bb;
  const char trana = 'N';
  sb03my_(&trana, &n, S.data(), &n, Y.data(), &n, &r.scale, &info, 1);
  if (info < 0) throw Error("output_covariance: SB03MY argument " + std::to_string(-info));
  if (info > 0) r.status = LyapunovStatus::perturbed;
  unscale_symmetric(Y, r.scale);
  const Eigen::MatrixXd CV = C * V;
  r.P = CV * Y * CV.transpose();
  r.P = 0.5 * (r.P + r.P.transpose()).eval();
  require_finite_result(r.P, "output covariance (Lyapunov solve, SB03MY)", "P");
  // Residual S^T Y + Y S + b b^T = M^T + M + b b^T with M = Y S: S is quasi-triangular, so
  // M = Y triu(S) (DTRMM, n^3 flops) plus the 2 x 2 blocks' subdiagonal entries.
  Eigen::MatrixXd M = Y;
  const char right = 'R', upper = 'U', notrans = 'N', nonunit = 'N';
  const double one = 1.0;
  dtrmm_(&right, &upper, &notrans, &nonunit, &n, &n, &one, S.data(), &n, M.data(), &n, 1, 1, 1, 1);
  for (int j = 0; j + 1 < n; ++j)
    if (S(j + 1, j) != 0.0) M.col(j) += S(j + 1, j) * Y.col(j + 1);
  const double res = (M + M.transpose() + bb).norm();
  const double denom =
      2.0 * S.norm() * Y.norm() + bb.norm();  // DGEES zeroes S below the subdiagonal
  r.residual = denom > 0 ? res / denom : res;
  return r;
}

}  // namespace ase
