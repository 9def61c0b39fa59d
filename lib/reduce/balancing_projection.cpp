#include "asekit/reduce/balancing_projection.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "asekit/core/error.hpp"

// BLAS/LAPACK prototypes (Fortran ABI, hidden CHARACTER lengths last).
extern "C" {
void dtrmm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb, std::size_t, std::size_t, std::size_t, std::size_t);
void dgesdd_(const char* jobz, const int* m, const int* n, double* a, const int* lda, double* s,
             double* u, const int* ldu, double* vt, const int* ldvt, double* work, const int* lwork,
             int* iwork, int* info, std::size_t);
void dgesvd_(const char* jobu, const char* jobvt, const int* m, const int* n, double* a,
             const int* lda, double* s, double* u, const int* ldu, double* vt, const int* ldvt,
             double* work, const int* lwork, int* info, std::size_t, std::size_t);
void dgebrd_(const int* m, const int* n, double* a, const int* lda, double* d, double* e,
             double* tauq, double* taup, double* work, const int* lwork, int* info);
void dbdsqr_(const char* uplo, const int* n, const int* ncvt, const int* nru, const int* ncc,
             double* d, double* e, double* vt, const int* ldvt, double* u, const int* ldu,
             double* c, const int* ldc, double* work, int* info, std::size_t);
void dbdsvdx_(const char* uplo, const char* jobz, const char* range, const int* n, const double* d,
              const double* e, const double* vl, const double* vu, const int* il, const int* iu,
              int* ns, double* s, double* z, const int* ldz, double* work, int* iwork, int* info,
              std::size_t, std::size_t, std::size_t);
void dormbr_(const char* vect, const char* side, const char* trans, const int* m, const int* n,
             const int* k, const double* a, const int* lda, const double* tau, double* c,
             const int* ldc, double* work, const int* lwork, int* info, std::size_t, std::size_t,
             std::size_t);
}

namespace ase {

namespace {

/// Singular values (all, decreasing) and the leading singular vectors of a square matrix.
struct Svd {
  Vector s;
  Matrix U, VT;  ///< n x k and k x n (k = n for the full SVD)
};

/// Full SVD of a square matrix (destroyed): DGESDD, and DGESVD when DGESDD does not converge.
Svd svd_square(Matrix M) {
  const int n = static_cast<int>(M.rows()), ld = std::max(1, n);
  Svd r{Vector(n), Matrix(n, n), Matrix(n, n)};
  const Matrix copy = M;
  std::vector<int> iwork(static_cast<std::size_t>(std::max(1, 8 * n)));
  double query = 0.0;
  int lwork = -1, info = 0;
  dgesdd_("S", &n, &n, M.data(), &ld, r.s.data(), r.U.data(), &ld, r.VT.data(), &ld, &query, &lwork,
          iwork.data(), &info, 1);
  lwork = std::max(1, static_cast<int>(query));
  std::vector<double> work(static_cast<std::size_t>(lwork));
  dgesdd_("S", &n, &n, M.data(), &ld, r.s.data(), r.U.data(), &ld, r.VT.data(), &ld, work.data(),
          &lwork, iwork.data(), &info, 1);
  if (info == 0) return r;
  M = copy;
  lwork = -1;
  dgesvd_("S", "S", &n, &n, M.data(), &ld, r.s.data(), r.U.data(), &ld, r.VT.data(), &ld, &query,
          &lwork, &info, 1, 1);
  lwork = std::max(1, static_cast<int>(query));
  work.assign(static_cast<std::size_t>(lwork), 0.0);
  dgesvd_("S", "S", &n, &n, M.data(), &ld, r.s.data(), r.U.data(), &ld, r.VT.data(), &ld,
          work.data(), &lwork, &info, 1, 1);
  if (info != 0)
    throw NumericalError(
        "balanced truncation: the singular value decomposition of the Gramian "
        "factor product did not converge (DGESDD and DGESVD, INFO = " +
        std::to_string(info) + ")");
  return r;
}

/// Bidiagonal reduction B = Q^T M P (DGEBRD, blocked), all singular values of B from DBDSQR
/// (dqds, O(n^2)), and the first `r` singular vector pairs from DBDSVDX (bisection and inverse
/// iteration on the Golub-Kahan tridiagonal), transformed back by DORMBR. About three times
/// cheaper than the full DGESDD when r << n; `select` picks r from the singular values.
/// Returns false (and leaves `out` unset) when r > n/2 (the full SVD is then about as cheap)
/// or when DBDSVDX does not deliver.
template <class Select>
bool svd_leading(Matrix M, Select select, Svd& out) {
  const int n = static_cast<int>(M.rows());
  Vector d(n), e(std::max(1, n - 1)), tauq(n), taup(n);
  double query = 0.0;
  int lwork = -1, info = 0;
  dgebrd_(&n, &n, M.data(), &n, d.data(), e.data(), tauq.data(), taup.data(), &query, &lwork,
          &info);
  lwork = std::max(1, static_cast<int>(query));
  std::vector<double> work(static_cast<std::size_t>(std::max(lwork, 14 * n)));
  dgebrd_(&n, &n, M.data(), &n, d.data(), e.data(), tauq.data(), taup.data(), work.data(), &lwork,
          &info);
  if (info != 0) return false;
  Vector s = d, es = e;
  const int zero = 0, one = 1;
  double dummy = 0.0;
  dbdsqr_("U", &n, &zero, &zero, &zero, s.data(), es.data(), &dummy, &one, &dummy, &one, &dummy,
          &one, work.data(), &info, 1);
  if (info != 0) return false;
  const int r = select(s);
  if (r > n / 2) return false;
  if (r <= 0) {
    out = {s, Matrix(n, 0), Matrix(0, n)};
    return true;
  }
  // Singular values at round-off level (asked for more than the numerical rank) form a cluster
  // at zero for which DBDSVDX's inverse iteration writes more vectors than requested (seen with
  // LAPACK 3.11: a heap overrun with r + 1 columns): the full SVD handles them.
  if (s(r - 1) <= n * std::numeric_limits<double>::epsilon() * s(0)) return false;
  const int ldz = 2 * n;
  Matrix Z(ldz, ldz);  // DBDSVDX asks for r + 1 columns; see above
  Vector sv(n);
  std::vector<int> iwork(static_cast<std::size_t>(12 * n));
  int found = 0;
  const double vl = 0.0, vu = 0.0;
  dbdsvdx_("U", "V", "I", &n, d.data(), e.data(), &vl, &vu, &one, &r, &found, sv.data(), Z.data(),
           &ldz, work.data(), iwork.data(), &info, 1, 1, 1);
  if (info != 0 || found != r) return false;
  Matrix U = Z.topLeftCorner(n, r), V = Z.block(n, 0, n, r);
  const int ldm = n;
  lwork = -1;
  dormbr_("Q", "L", "N", &n, &r, &n, M.data(), &ldm, tauq.data(), U.data(), &n, &query, &lwork,
          &info, 1, 1, 1);
  lwork = std::max(1, static_cast<int>(query));
  work.assign(static_cast<std::size_t>(std::max(lwork, 1)), 0.0);
  dormbr_("Q", "L", "N", &n, &r, &n, M.data(), &ldm, tauq.data(), U.data(), &n, work.data(), &lwork,
          &info, 1, 1, 1);
  if (info != 0) return false;
  lwork = -1;
  dormbr_("P", "L", "N", &n, &r, &n, M.data(), &ldm, taup.data(), V.data(), &n, &query, &lwork,
          &info, 1, 1, 1);
  lwork = std::max(1, static_cast<int>(query));
  work.assign(static_cast<std::size_t>(std::max(lwork, 1)), 0.0);
  dormbr_("P", "L", "N", &n, &r, &n, M.data(), &ldm, taup.data(), V.data(), &n, work.data(), &lwork,
          &info, 1, 1, 1);
  if (info != 0) return false;
  out = {s, std::move(U), V.transpose()};
  return true;
}

/// Orthonormal basis of the columns of X (n x r, full column rank): thin Householder Q.
Matrix orthonormal_columns(const Matrix& X) {
  const Eigen::HouseholderQR<Matrix> qr(X);
  return qr.householderQ() * Matrix::Identity(X.rows(), X.cols());
}

}  // namespace

BalancingProjection balancing_projection(const Matrix& S, const Matrix& R,
                                         const OrderSelection& select,
                                         Balancing balancing) {
  const int n = static_cast<int>(S.rows());
  if (S.cols() != n || R.rows() != n || R.cols() != n)
    throw DimensionError("balancing_projection: S is " + std::to_string(S.rows()) + "x" +
                         std::to_string(S.cols()) + ", R " + std::to_string(R.rows()) + "x" +
                         std::to_string(R.cols()));
  BalancingProjection p;
  if (n == 0) {
    p.Tr = Matrix(0, 0);
    p.Tl = Matrix(0, 0);
    return p;
  }
  // M = R S with R upper triangular (BLAS level 3).
  Matrix M = S;
  const double one = 1.0;
  dtrmm_("L", "U", "N", "N", &n, &n, &one, R.data(), &n, M.data(), &n, 1, 1, 1, 1);
  // Order from the singular values (the same rule whichever SVD delivers them).
  auto choose = [&](const Vector& sv) {
    p.hsv = sv;
    const double atol = n * std::numeric_limits<double>::epsilon() * sv(0);
    p.minimal_order = static_cast<int>((sv.array() > atol).count());
    if (select.order) {
      p.order = *select.order;
    } else {
      const double tol = std::max(select.tolerance.value_or(0.0), atol);
      p.order = static_cast<int>((sv.array() > tol).count());
    }
    return p.order > p.minimal_order ? 0 : p.order;
  };
  Svd svd;
  // Leading vectors only (r <= n/2); otherwise, or if DBDSVDX fails, the full SVD.
  if (!svd_leading(M, choose, svd)) {
    svd = svd_square(std::move(M));
    choose(svd.s);
  }
  const int r = p.order;
  if (r < 0 || r > p.minimal_order) return p;  // the caller reports the order error
  const Matrix V1 = svd.VT.topRows(r).transpose(), U1 = svd.U.leftCols(r);
  if (balancing == Balancing::square_root) {
    const Vector w = p.hsv.head(r).cwiseSqrt().cwiseInverse();
    p.Tr = S * V1 * w.asDiagonal();
    p.Tl = w.asDiagonal() * (U1.transpose() * R.triangularView<Eigen::Upper>());
  } else {
    p.Tr = orthonormal_columns(S * V1);
    const Matrix Y = orthonormal_columns(R.triangularView<Eigen::Upper>().transpose() * U1);
    p.Tl = (Y.transpose() * p.Tr).partialPivLu().solve(Y.transpose());
  }
  return p;
}

}  // namespace ase
