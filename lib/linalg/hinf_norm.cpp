#include "asekit/linalg/hinf_norm.hpp"

#include <algorithm>
#include <complex>
#include <cstddef>
#include <limits>
#include <vector>

#include "asekit/core/error.hpp"

// AB13DD (SLICOT 5.7): DICO, JOBE, EQUIL, JOBD, N, M, P, FPEAK(2), A, LDA, E, LDE, B, LDB, C, LDC,
// D, LDD, GPEAK(2), TOL, IWORK(N), DWORK(LDWORK), LDWORK, CWORK(LCWORK) complex*16, LCWORK, INFO.
extern "C" void ab13dd_(const char* dico, const char* jobe, const char* equil, const char* jobd,
                        const int* n, const int* m, const int* p, double* fpeak, double* a,
                        const int* lda, double* e, const int* lde, double* b, const int* ldb,
                        double* c, const int* ldc, double* d, const int* ldd, double* gpeak,
                        const double* tol, int* iwork, double* dwork, const int* ldwork,
                        std::complex<double>* cwork, const int* lcwork, int* info, std::size_t,
                        std::size_t, std::size_t, std::size_t);

namespace ase {

LinfNorm linf_norm(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                   double tol) {
  const long n = A.rows(), m = B.cols(), p = C.rows();
  if (A.cols() != n || B.rows() != n || C.cols() != n || D.rows() != p || D.cols() != m)
    throw DimensionError("linf_norm: inconsistent sizes of A, B, C, D");
  LinfNorm r;
  if (m == 0 || p == 0) {
    r.status = {"AB13DD", 0, 0, {}};
    return r;
  }
  Matrix a = n ? A : Matrix::Zero(1, 1), b = n ? B : Matrix::Zero(1, m),
         c = n ? C : Matrix::Zero(p, 1), d = D, e = Matrix::Zero(1, 1);
  // "An easily computable upper bound" of LDWORK from the AB13DD documentation.
  const long minpm = std::min(p, m);
  const long ldwork = std::max(1L, 15 * n * n + p * p + m * m + (6 * n + 3) * (p + m) + 4 * p * m +
                                       n * m + 22 * n + 7 * minpm) +
                      64 * n;
  const long lcwork = std::max(1L, (n + m) * (n + p) + 2 * minpm + std::max(p, m)) + 64 * n;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<std::complex<double>> cwork(static_cast<std::size_t>(lcwork));
  std::vector<int> iwork(static_cast<std::size_t>(std::max(1L, n)));
  const int ni = static_cast<int>(n), mi = static_cast<int>(m), pi = static_cast<int>(p);
  const int lda = std::max(1, ni), lde = 1, ldb = std::max(1, ni), ldc = std::max(1, pi),
            ldd = std::max(1, pi), ldw = static_cast<int>(ldwork), lcw = static_cast<int>(lcwork);
  double fpeak[2] = {0.0, 1.0}, gpeak[2] = {0.0, 1.0};
  int info = 0;
  ab13dd_("C", "I", "N", "D", &ni, &mi, &pi, fpeak, a.data(), &lda, e.data(), &lde, b.data(),
          &ldb, c.data(), &ldc, d.data(), &ldd, gpeak, &tol, iwork.data(), dwork.data(), &ldw,
          cwork.data(), &lcw, &info, 1, 1, 1, 1);
  r.status = {"AB13DD", info, 0, {}};
  switch (info) {
    case 0: break;
    case 1: r.status.message = "AB13DD: the matrix E is numerically singular"; break;
    case 2: r.status.message = "AB13DD: the QR/QZ algorithm for the eigenvalues did not converge"; break;
    case 3: r.status.message = "AB13DD: the SVD of G(jw) did not converge"; break;
    case 4: r.status.message = "AB13DD: the tolerance is too small and the iteration did not converge"; break;
    default: r.status.message = "AB13DD: illegal argument " + std::to_string(-info); break;
  }
  if (info != 0) return r;
  r.norm = gpeak[1] == 0.0 ? std::numeric_limits<double>::infinity() : gpeak[0];
  r.peak_frequency = fpeak[1] == 0.0 ? std::numeric_limits<double>::infinity() : fpeak[0];
  if (gpeak[1] == 0.0) r.status.message = "AB13DD: the gain is infinite (a pole on the imaginary axis)";
  return r;
}

}  // namespace ase
