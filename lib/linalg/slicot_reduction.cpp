#include "asekit/linalg/slicot_reduction.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

#include "asekit/core/error.hpp"

// SLICOT prototypes (Fortran 77, gfortran ABI: every argument by reference, hidden CHARACTER
// lengths appended). Argument lists checked against the SLICOT 5.7 routine documentation.
extern "C" {
void ab09ad_(const char* dico, const char* job, const char* equil, const char* ordsel, const int* n,
             const int* m, const int* p, int* nr, double* a, const int* lda, double* b,
             const int* ldb, double* c, const int* ldc, double* hsv, const double* tol, int* iwork,
             double* dwork, const int* ldwork, int* iwarn, int* info, std::size_t, std::size_t,
             std::size_t, std::size_t);
void ab09bd_(const char* dico, const char* job, const char* equil, const char* ordsel, const int* n,
             const int* m, const int* p, int* nr, double* a, const int* lda, double* b,
             const int* ldb, double* c, const int* ldc, double* d, const int* ldd, double* hsv,
             const double* tol1, const double* tol2, int* iwork, double* dwork, const int* ldwork,
             int* iwarn, int* info, std::size_t, std::size_t, std::size_t, std::size_t);
void ab09md_(const char* dico, const char* job, const char* equil, const char* ordsel, const int* n,
             const int* m, const int* p, int* nr, const double* alpha, double* a, const int* lda,
             double* b, const int* ldb, double* c, const int* ldc, int* ns, double* hsv,
             const double* tol, int* iwork, double* dwork, const int* ldwork, int* iwarn, int* info,
             std::size_t, std::size_t, std::size_t, std::size_t);
void ab09nd_(const char* dico, const char* job, const char* equil, const char* ordsel, const int* n,
             const int* m, const int* p, int* nr, const double* alpha, double* a, const int* lda,
             double* b, const int* ldb, double* c, const int* ldc, double* d, const int* ldd,
             int* ns, double* hsv, const double* tol1, const double* tol2, int* iwork,
             double* dwork, const int* ldwork, int* iwarn, int* info, std::size_t, std::size_t,
             std::size_t, std::size_t);
void tb01kd_(const char* dico, const char* stdom, const char* joba, const int* n, const int* m,
             const int* p, const double* alpha, double* a, const int* lda, double* b,
             const int* ldb, double* c, const int* ldc, int* ndim, double* u, const int* ldu,
             double* wr, double* wi, double* dwork, const int* ldwork, int* info, std::size_t,
             std::size_t, std::size_t);
}

namespace ase {

namespace {

int as_int(Eigen::Index i) { return static_cast<int>(i); }
int ld(Eigen::Index rows) { return std::max(1, as_int(rows)); }

/// Minimum LDWORK of AB09AD/BD/MD/ND, N*(2N+max(N,M,P)+5) + N(N+1)/2, plus room for the
/// blocked LAPACK calls inside ("for optimum performance LDWORK should be larger").
int workspace(int n, int m, int p) {
  const long need = static_cast<long>(n) * (2L * n + std::max({n, m, p}) + 5) +
                    static_cast<long>(n) * (n + 1) / 2;
  return static_cast<int>(std::max(1L, need + 64L * n));
}

void check_sizes(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix* D,
                 const char* routine) {
  const auto n = A.rows();
  if (A.cols() != n || B.rows() != n || C.cols() != n ||
      (D && (D->rows() != C.rows() || D->cols() != B.cols())))
    throw DimensionError(std::string(routine) + ": inconsistent sizes A " +
                         std::to_string(A.rows()) + "x" + std::to_string(A.cols()) + ", B " +
                         std::to_string(B.rows()) + "x" + std::to_string(B.cols()) + ", C " +
                         std::to_string(C.rows()) + "x" + std::to_string(C.cols()));
}

/// INFO and IWARN of the AB09 family in words (SLICOT documentation, "Error Indicator").
Status make_status(const char* routine, int info, int iwarn, bool split) {
  Status s{routine, info, iwarn, {}};
  const std::string r = routine;
  if (info < 0) {
    s.message = r + ": argument " + std::to_string(-info) + " had an illegal value (wrapper bug)";
  } else if (info == 1) {
    s.message = split ? r + ": the computation of the ordered real Schur form of A failed"
                      : r + ": the reduction of A to real Schur form failed";
  } else if (info == 2) {
    s.message = split ? r + ": the stable/unstable separation failed because eigenvalues lie "
                            "very close to the boundary ALPHA; move ALPHA"
                      : r + ": the state matrix A is not stable (use the stable/unstable split "
                            "with an explicit ALPHA)";
  } else if (info == 3) {
    s.message = r + ": the computation of the Hankel singular values failed";
  } else if (info > 0) {
    s.message = r + ": INFO = " + std::to_string(info);
  }
  if (info == 0 && iwarn == 1)
    s.message = r +
                ": the requested order exceeds the order of a minimal realization; the order "
                "was lowered to the minimal order";
  if (info == 0 && iwarn == 2)
    s.message = r +
                ": the requested order is below the number of unstable poles; the order was "
                "raised to keep every unstable pole";
  return s;
}

char job_char(Balancing b) { return b == Balancing::square_root ? 'B' : 'N'; }

/// Shared body of the four AB09 routines: copies, calls, trims to the reduced order.
template <class Call>
Ab09Result run_ab09(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                    const Ab09Request& req, const char* routine, bool split, Call call) {
  Ab09Result r;
  Matrix a = A, b = B, c = C, d = D;
  const int n = as_int(A.rows()), m = as_int(B.cols()), p = as_int(C.rows());
  // SLICOT wants LDB >= max(1,N) even when M = 0; Eigen gives a null pointer for empty
  // matrices, so empty arrays get one dummy element.
  if (b.size() == 0) b.resize(std::max(1, n), std::max(1, m)), b.setZero();
  if (c.size() == 0) c.resize(std::max(1, p), std::max(1, n)), c.setZero();
  if (d.size() == 0) d.resize(std::max(1, p), std::max(1, m)), d.setZero();
  if (a.size() == 0) a.resize(1, 1), a.setZero();
  Vector hsv = Vector::Zero(std::max(1, n));
  std::vector<int> iwork(static_cast<std::size_t>(std::max(1, 2 * n)));
  const int ldwork = workspace(n, m, p);
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  int nr = req.fixed_order ? req.order : 0, ns = n, iwarn = 0, info = 0;
  call(n, m, p, nr, a, b, c, d, ns, hsv, iwork, dwork, ldwork, iwarn, info);
  r.status = make_status(routine, info, iwarn, split);
  if (info != 0) return r;
  r.order = nr;
  r.num_unstable = n - ns;
  // AB09BD and AB09ND return the order of a minimal realization of the stable part in IWORK(1).
  if (routine[4] == 'B' || routine[4] == 'N') r.minimal_order = iwork[0];
  if (std::min({n, m, p}) > 0) r.hsv = hsv.head(ns);
  r.A = a.topLeftCorner(nr, nr);
  r.B = b.topRows(nr).leftCols(m);
  r.C = c.topRows(p).leftCols(nr);
  r.D = d.topRows(p).leftCols(m);
  return r;
}

}  // namespace

Ab09Result ab09ad(const Matrix& A, const Matrix& B, const Matrix& C, const Ab09Request& req) {
  check_sizes(A, B, C, nullptr, "AB09AD");
  const Matrix D = Matrix::Zero(C.rows(), B.cols());
  auto r = run_ab09(
      A, B, C, D, req, "AB09AD", false,
      [&](int n, int m, int p, int& nr, Matrix& a, Matrix& b, Matrix& c, Matrix&, int&, Vector& hsv,
          std::vector<int>& iw, std::vector<double>& dw, int ldw, int& iwarn, int& info) {
        const char job = job_char(req.balancing), eq = req.equilibrate ? 'S' : 'N',
                   os = req.fixed_order ? 'F' : 'A';
        const int lda = ld(a.rows()), ldb = ld(b.rows()), ldc = ld(c.rows());
        ab09ad_("C", &job, &eq, &os, &n, &m, &p, &nr, a.data(), &lda, b.data(), &ldb, c.data(),
                &ldc, hsv.data(), &req.tol1, iw.data(), dw.data(), &ldw, &iwarn, &info, 1, 1, 1, 1);
      });
  if (r.status.ok()) r.D = D;  // B&T leaves D unchanged
  return r;
}

Ab09Result ab09bd(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                  const Ab09Request& req) {
  check_sizes(A, B, C, &D, "AB09BD");
  return run_ab09(A, B, C, D, req, "AB09BD", false,
                  [&](int n, int m, int p, int& nr, Matrix& a, Matrix& b, Matrix& c, Matrix& d,
                      int&, Vector& hsv, std::vector<int>& iw, std::vector<double>& dw, int ldw,
                      int& iwarn, int& info) {
                    const char job = job_char(req.balancing), eq = req.equilibrate ? 'S' : 'N',
                               os = req.fixed_order ? 'F' : 'A';
                    const int lda = ld(a.rows()), ldb = ld(b.rows()), ldc = ld(c.rows()),
                              ldd = ld(d.rows());
                    ab09bd_("C", &job, &eq, &os, &n, &m, &p, &nr, a.data(), &lda, b.data(), &ldb,
                            c.data(), &ldc, d.data(), &ldd, hsv.data(), &req.tol1, &req.tol2,
                            iw.data(), dw.data(), &ldw, &iwarn, &info, 1, 1, 1, 1);
                  });
}

Ab09Result ab09md(const Matrix& A, const Matrix& B, const Matrix& C, const Ab09Request& req) {
  check_sizes(A, B, C, nullptr, "AB09MD");
  const Matrix D = Matrix::Zero(C.rows(), B.cols());
  auto r = run_ab09(A, B, C, D, req, "AB09MD", true,
                    [&](int n, int m, int p, int& nr, Matrix& a, Matrix& b, Matrix& c, Matrix&,
                        int& ns, Vector& hsv, std::vector<int>& iw, std::vector<double>& dw,
                        int ldw, int& iwarn, int& info) {
                      const char job = job_char(req.balancing), eq = req.equilibrate ? 'S' : 'N',
                                 os = req.fixed_order ? 'F' : 'A';
                      const int lda = ld(a.rows()), ldb = ld(b.rows()), ldc = ld(c.rows());
                      ab09md_("C", &job, &eq, &os, &n, &m, &p, &nr, &req.alpha, a.data(), &lda,
                              b.data(), &ldb, c.data(), &ldc, &ns, hsv.data(), &req.tol1, iw.data(),
                              dw.data(), &ldw, &iwarn, &info, 1, 1, 1, 1);
                    });
  if (r.status.ok()) r.D = D;
  return r;
}

Ab09Result ab09nd(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                  const Ab09Request& req) {
  check_sizes(A, B, C, &D, "AB09ND");
  return run_ab09(
      A, B, C, D, req, "AB09ND", true,
      [&](int n, int m, int p, int& nr, Matrix& a, Matrix& b, Matrix& c, Matrix& d, int& ns,
          Vector& hsv, std::vector<int>& iw, std::vector<double>& dw, int ldw, int& iwarn,
          int& info) {
        const char job = job_char(req.balancing), eq = req.equilibrate ? 'S' : 'N',
                   os = req.fixed_order ? 'F' : 'A';
        const int lda = ld(a.rows()), ldb = ld(b.rows()), ldc = ld(c.rows()), ldd = ld(d.rows());
        ab09nd_("C", &job, &eq, &os, &n, &m, &p, &nr, &req.alpha, a.data(), &lda, b.data(), &ldb,
                c.data(), &ldc, d.data(), &ldd, &ns, hsv.data(), &req.tol1, &req.tol2, iw.data(),
                dw.data(), &ldw, &iwarn, &info, 1, 1, 1, 1);
      });
}

SpectralSplit tb01kd_unstable_first(const Matrix& A, const Matrix& B, const Matrix& C,
                                    double alpha) {
  check_sizes(A, B, C, nullptr, "TB01KD");
  SpectralSplit s;
  const int n = as_int(A.rows()), m = as_int(B.cols()), p = as_int(C.rows());
  s.A = A;
  s.B = B;
  s.C = C;
  if (n == 0) {
    s.U = Matrix(0, 0);
    s.status = {"TB01KD", 0, 0, {}};
    return s;
  }
  Matrix b = B.cols() ? B : Matrix::Zero(n, 1);
  Matrix c = C.rows() ? C : Matrix::Zero(1, n);
  Matrix u(n, n);
  Vector wr(n), wi(n);
  const int ldwork = std::max(1, 3 * n + 64 * n);
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  const int lda = n, ldb = n, ldc = ld(c.rows()), ldu = n;
  int ndim = 0, info = 0;
  tb01kd_("C", "U", "G", &n, &m, &p, &alpha, s.A.data(), &lda, b.data(), &ldb, c.data(), &ldc,
          &ndim, u.data(), &ldu, wr.data(), wi.data(), dwork.data(), &ldwork, &info, 1, 1, 1);
  s.status = {"TB01KD", info, 0, {}};
  if (info == 1) s.status.message = "TB01KD: the QR algorithm failed to compute the eigenvalues";
  if (info == 2) s.status.message = "TB01KD: reordering of the real Schur form failed";
  if (info == 3)
    s.status.message =
        "TB01KD: separation failed because eigenvalues lie very close to ALPHA; move ALPHA";
  if (info < 0) s.status.message = "TB01KD: illegal argument " + std::to_string(-info);
  s.num_unstable = ndim;
  s.U = std::move(u);
  s.B = b.leftCols(m);
  s.C = c.topRows(p);
  return s;
}

}  // namespace ase
