#include "asekit/linalg/slicot_gramian.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

#include "asekit/core/error.hpp"

// SLICOT prototypes (gfortran ABI: arguments by reference, LOGICAL as a 4-byte int, hidden
// CHARACTER lengths last). Argument lists from the SLICOT routine documentation.
extern "C" {
void sb03ou_(const int* discr, const int* ltrans, const int* n, const int* m, const double* a,
             const int* lda, double* b, const int* ldb, double* tau, double* u, const int* ldu,
             double* scale, double* dwork, const int* ldwork, int* info);
void tb01id_(const char* job, const int* n, const int* m, const int* p, double* maxred, double* a,
             const int* lda, double* b, const int* ldb, double* c, const int* ldc, double* scale,
             int* info, std::size_t);
}

namespace ase {

namespace {

Status sb03ou_status(int info, const char* which) {
  Status s{"SB03OU", info, 0, {}};
  const std::string w = which;
  if (info == 1) {  // a warning: perturbed values were used
    s.info = 0;
    s.iwarn = 1;
    s.message = "SB03OU: the " + w + " Lyapunov equation is nearly singular (A only just stable)";
  } else if (info == 2) {
    s.message = "SB03OU: the state matrix is not stable (" + w + " Gramian)";
  } else if (info == 3 || info == 4) {
    s.message = "SB03OU: A is not in standardized real Schur form (" + w + " Gramian)";
  } else if (info < 0) {
    s.message = "SB03OU: argument " + std::to_string(-info) + " had an illegal value (wrapper bug)";
  }
  return s;
}

/// Upper triangular U with U^T U = X, A^T X + X A + F^T F = 0 (SB03OU, LTRANS = .FALSE.).
/// F is k x n. Returns U / scale so that the equation holds unscaled.
Matrix observability_factor(const Matrix& A, const Matrix& F, Status& status, const char* which) {
  const int n = static_cast<int>(A.rows()), k = static_cast<int>(F.rows());
  const int ldb = std::max({1, n, k});
  Matrix b = Matrix::Zero(ldb, std::max(1, n));
  b.topLeftCorner(k, n) = F;
  Matrix u = Matrix::Zero(std::max(1, n), std::max(1, n));
  std::vector<double> tau(static_cast<std::size_t>(std::max({1, n, k})));
  const int ldwork = std::max(1, 64 * n);
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  const int discr = 0, ltrans = 0, lda = std::max(1, n), ldu = std::max(1, n);
  double scale = 1.0;
  int info = 0;
  sb03ou_(&discr, &ltrans, &n, &k, A.data(), &lda, b.data(), &ldb, tau.data(), u.data(), &ldu,
          &scale, dwork.data(), &ldwork, &info);
  status = sb03ou_status(info, which);
  if (!status.ok() || n == 0) return Matrix::Zero(n, n);
  Matrix U = u.topLeftCorner(n, n).triangularView<Eigen::Upper>();
  if (scale != 1.0) U /= scale;
  return U;
}

}  // namespace

GramianFactors gramian_factors_schur(const Matrix& A, const Matrix& B, const Matrix& C) {
  const auto n = A.rows();
  if (A.cols() != n || B.rows() != n || C.cols() != n)
    throw DimensionError("gramian_factors_schur: A " + std::to_string(A.rows()) + "x" +
                         std::to_string(A.cols()) + ", B " + std::to_string(B.rows()) +
                         " rows, C " + std::to_string(C.cols()) + " columns");
  GramianFactors g;
  g.R = observability_factor(A, C, g.status, "observability");
  if (!g.status.ok()) return g;
  // Flip: At(i,j) = A(n-1-j, n-1-i), Bt(k,j) = B(n-1-j, k); then S(i,j) = U(n-1-j, n-1-i).
  const Matrix At = A.transpose().colwise().reverse().rowwise().reverse();
  const Matrix Bt = B.transpose().rowwise().reverse();
  Status ps;
  const Matrix U = observability_factor(At, Bt, ps, "controllability");
  if (!ps.ok()) {
    g.status = ps;
    return g;
  }
  if (ps.iwarn) g.status = ps;
  g.S = U.transpose().colwise().reverse().rowwise().reverse();
  return g;
}

Vector tb01id_scale(Matrix& A, Matrix& B, Matrix& C) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols()),
            p = static_cast<int>(C.rows());
  Vector scale = Vector::Ones(std::max(1, n));
  if (n == 0) return Vector();
  Matrix b = m ? B : Matrix::Zero(n, 1);
  Matrix c = p ? C : Matrix::Zero(1, n);
  const int lda = n, ldb = n, ldc = static_cast<int>(c.rows());
  double maxred = 0.0;  // <= 0: SLICOT's default 10
  int info = 0;
  tb01id_("A", &n, &m, &p, &maxred, A.data(), &lda, b.data(), &ldb, c.data(), &ldc, scale.data(),
          &info, 1);
  if (info != 0)
    throw Error("TB01ID: argument " + std::to_string(-info) + " illegal (wrapper bug)");
  if (m) B = b;
  if (p) C = c;
  return scale;
}

}  // namespace ase
