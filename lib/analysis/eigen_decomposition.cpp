#include "analysis/eigen_decomposition.hpp"

#include <cstddef>
#include <string>

#include "core/error.hpp"

extern "C" void dgeev_(const char* jobvl, const char* jobvr, const int* n, double* a,
                       const int* lda, double* wr, double* wi, double* vl, const int* ldvl,
                       double* vr, const int* ldvr, double* work, const int* lwork, int* info,
                       std::size_t jobvl_len, std::size_t jobvr_len);

namespace ase {

EigenDecomposition eigen_decomposition(const Matrix& A, bool with_vectors) {
  if (A.rows() != A.cols()) {
    throw DimensionError("eigen_decomposition: matrix is " + std::to_string(A.rows()) + "x" +
                         std::to_string(A.cols()) + ", expected square");
  }
  require_finite(A, "A");
  const int n = static_cast<int>(A.rows());
  EigenDecomposition out;
  if (n == 0) return out;
  Matrix a = A;
  Vector wr(n), wi(n);
  Matrix vr(with_vectors ? n : 1, with_vectors ? n : 1);
  double dummy = 0.0;
  const int one = 1;
  const int ldvr = with_vectors ? n : 1;
  const char jobvl = 'N';
  const char jobvr = with_vectors ? 'V' : 'N';
  int info = 0;
  int lwork = -1;
  double query = 0.0;
  dgeev_(&jobvl, &jobvr, &n, a.data(), &n, wr.data(), wi.data(), &dummy, &one, vr.data(), &ldvr,
         &query, &lwork, &info, 1, 1);
  lwork = std::max(static_cast<int>(query), 4 * n);
  Vector work(lwork);
  dgeev_(&jobvl, &jobvr, &n, a.data(), &n, wr.data(), wi.data(), &dummy, &one, vr.data(), &ldvr,
         work.data(), &lwork, &info, 1, 1);
  if (info > 0) {
    throw NumericalError("eigen_decomposition: the QR algorithm did not converge (dgeev info " +
                         std::to_string(info) + ")");
  }
  if (info < 0) throw Error("eigen_decomposition: dgeev argument " + std::to_string(-info));
  out.values.resize(n);
  for (int k = 0; k < n; ++k) out.values(k) = {wr(k), wi(k)};
  if (!with_vectors) return out;
  // dgeev stores a complex pair (k, k+1) as columns v_k = re + i im, v_k+1 = re - i im.
  out.vectors.resize(n, n);
  for (int k = 0; k < n; ++k) {
    if (wi(k) != 0.0 && k + 1 < n) {
      for (int r = 0; r < n; ++r) {
        out.vectors(r, k) = {vr(r, k), vr(r, k + 1)};
        out.vectors(r, k + 1) = {vr(r, k), -vr(r, k + 1)};
      }
      ++k;
    } else {
      out.vectors.col(k) = vr.col(k).cast<std::complex<double>>();
    }
  }
  for (int k = 0; k < n; ++k) {
    const double norm = out.vectors.col(k).norm();
    if (norm > 0.0) out.vectors.col(k) /= norm;
  }
  return out;
}

}  // namespace ase
