#include "asekit/structure/symmetric_eigen.hpp"

#include <Eigen/CholmodSupport>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <string>

#include "asekit/core/error.hpp"

extern "C" void dsygvd_(const int* itype, const char* jobz, const char* uplo, const int* n,
                        double* a, const int* lda, double* b, const int* ldb, double* w,
                        double* work, const int* lwork, int* iwork, const int* liwork, int* info);

namespace ase {

SymmetricModes lowest_modes_dense(const Matrix& M, const Matrix& K, int count) {
  const int n = static_cast<int>(M.rows());
  Matrix A = K, B = M;
  Vector w(n);
  const int itype = 1;
  int lwork = -1, liwork = -1, info = 0, iwq = 0;
  double wq = 0;
  dsygvd_(&itype, "V", "L", &n, A.data(), &n, B.data(), &n, w.data(), &wq, &lwork, &iwq, &liwork,
          &info);
  lwork = static_cast<int>(wq);
  liwork = iwq;
  std::vector<double> work(static_cast<std::size_t>(std::max(1, lwork)));
  std::vector<int> iwork(static_cast<std::size_t>(std::max(1, liwork)));
  dsygvd_(&itype, "V", "L", &n, A.data(), &n, B.data(), &n, w.data(), work.data(), &lwork,
          iwork.data(), &liwork, &info);
  if (info > n)
    throw NumericalError("dense eigenanalysis: the mass matrix is not positive definite "
                         "(LAPACK dsygvd info " + std::to_string(info) +
                         "); a DOF has no mass or inertia");
  if (info != 0)
    throw NumericalError("dense eigenanalysis failed (LAPACK dsygvd info " +
                         std::to_string(info) + ")");
  const int m = std::min(count, n);
  return {w.head(m), A.leftCols(m)};
}

namespace {

// (K - sigma M)^-1 x through CHOLMOD, in the interface Spectra's shift-invert mode expects.
class CholmodShiftInvert {
 public:
  using Scalar = double;
  CholmodShiftInvert(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M)
      : K_(K), M_(M) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    const Eigen::SparseMatrix<double> A = K_ - sigma * M_;
    solver_.compute(A);
    if (solver_.info() != Eigen::Success)
      throw NumericalError("sparse eigenanalysis: CHOLMOD could not factor K - sigma M (sigma = " +
                           std::to_string(sigma) +
                           "); K is indefinite below the shift (an unstable or unconstrained "
                           "model?)");
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Vector> x(x_in, rows());
    Eigen::Map<Vector> y(y_out, rows());
    y = solver_.solve(x);
  }

 private:
  const Eigen::SparseMatrix<double>& K_;
  const Eigen::SparseMatrix<double>& M_;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver_;
};

}  // namespace

SymmetricModes lowest_modes_sparse(const Eigen::SparseMatrix<double>& M,
                                   const Eigen::SparseMatrix<double>& K, int count, double shift) {
  const int n = static_cast<int>(M.rows());
  if (count < 1 || count >= n)
    throw InputError("sparse eigenanalysis: " + std::to_string(count) + " modes requested from " +
                     std::to_string(n) + " DOFs; expected 1 .. n-1");
  CholmodShiftInvert op(K, M);
  Spectra::SparseSymMatProd<double> bop(M);
  const int ncv = std::min(n, std::max(2 * count + 1, count + 20));
  Spectra::SymGEigsShiftSolver<CholmodShiftInvert, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      solver(op, bop, count, ncv, shift);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw NumericalError("sparse eigenanalysis: Lanczos did not converge for " +
                         std::to_string(count) + " modes of " + std::to_string(n) + " DOFs");
  Vector lam = solver.eigenvalues();
  Matrix vec = solver.eigenvectors();
  // Spectra returns descending order of 1/(lambda - sigma), i.e. ascending lambda; sort anyway.
  std::vector<int> idx(static_cast<std::size_t>(lam.size()));
  for (int i = 0; i < lam.size(); ++i) idx[static_cast<std::size_t>(i)] = i;
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return lam(a) < lam(b); });
  SymmetricModes out{Vector(lam.size()), Matrix(n, lam.size())};
  for (int i = 0; i < lam.size(); ++i) {
    out.lambda(i) = lam(idx[static_cast<std::size_t>(i)]);
    out.vectors.col(i) = vec.col(idx[static_cast<std::size_t>(i)]);
  }
  return out;
}

}  // namespace ase
