#include "asekit/linalg/riccati.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "asekit/core/error.hpp"
#include "asekit/core/finite_result.hpp"
#include "asekit/core/state_space.hpp"

extern "C" {
// SLICOT SB02MD (column-major; Fortran LOGICAL is a 4-byte int; hidden string lengths last).
void sb02md_(const char* dico, const char* hinv, const char* uplo, const char* scal,
             const char* sort, const int* n, double* a, const int* lda, double* g, const int* ldg,
             double* q, const int* ldq, double* rcond, double* wr, double* wi, double* s,
             const int* lds, double* u, const int* ldu, int* iwork, double* dwork,
             const int* ldwork, int* bwork, int* info, std::size_t, std::size_t, std::size_t,
             std::size_t, std::size_t);
}

namespace ase {
namespace {

void require_square(const Eigen::MatrixXd& m, Eigen::Index n, const char* name) {
  if (m.rows() != n || m.cols() != n)
    throw DimensionError(std::string("solve_care: ") + name + " is " + std::to_string(m.rows()) +
                         "x" + std::to_string(m.cols()) + ", expected " + std::to_string(n) + "x" +
                         std::to_string(n));
}

}  // namespace

std::string_view to_string(RiccatiStatus s) {
  switch (s) {
    case RiccatiStatus::ok:
      return "ok";
    case RiccatiStatus::schur_failed:
      return "Hamiltonian Schur decomposition failed";
    case RiccatiStatus::reordering_failed:
      return "reordering of the Schur form failed";
    case RiccatiStatus::no_stable_subspace:
      return "fewer than n stable Hamiltonian eigenvalues (not stabilizable/detectable)";
    case RiccatiStatus::singular_u11:
      return "U11 singular: no stabilizing solution";
  }
  return "unknown";
}

RiccatiResult solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G,
                         const Eigen::MatrixXd& Q, bool scaling) {
  const Eigen::Index nn = A.rows();
  require_square(A, nn, "A");
  require_square(G, nn, "G");
  require_square(Q, nn, "Q");
  require_finite(A, "A");
  require_finite(G, "G");
  require_finite(Q, "Q");
  RiccatiResult r;
  const int n = static_cast<int>(nn);
  if (n == 0) return r;
  Eigen::MatrixXd a = A;
  Eigen::MatrixXd g = 0.5 * (G + G.transpose());
  Eigen::MatrixXd x = 0.5 * (Q + Q.transpose());
  const int n2 = 2 * n;
  Eigen::MatrixXd s(n2, n2), u(n2, n2);
  std::vector<double> wr(static_cast<std::size_t>(n2)), wi(static_cast<std::size_t>(n2));
  std::vector<int> iwork(static_cast<std::size_t>(n2)), bwork(static_cast<std::size_t>(n2));
  const int ldwork = std::max(2, 6 * n + 64 * n);
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  int info = 0;
  const char scal = scaling ? 'G' : 'N';
  sb02md_("C", "D", "U", &scal, "S", &n, a.data(), &n, g.data(), &n, x.data(), &n, &r.rcond,
          wr.data(), wi.data(), s.data(), &n2, u.data(), &n2, iwork.data(), dwork.data(), &ldwork,
          bwork.data(), &info, 1, 1, 1, 1, 1);
  if (info < 0)
    throw Error("solve_care: SB02MD rejected argument " + std::to_string(-info) +
                " (internal error)");
  switch (info) {
    case 0:
      break;
    case 2:
      r.status = RiccatiStatus::schur_failed;
      break;
    case 3:
      r.status = RiccatiStatus::reordering_failed;
      break;
    case 4:
      r.status = RiccatiStatus::no_stable_subspace;
      break;
    default:
      r.status = RiccatiStatus::singular_u11;
      break;
  }
  if (info != 0) {
    r.X = Eigen::MatrixXd::Constant(n, n, std::nan(""));
    return r;
  }
  r.X = 0.5 * (x + x.transpose());
  require_finite_result(r.X, "Riccati solve (SB02MD)", "X");
  r.closed_loop_eigenvalues.resize(n);
  for (int i = 0; i < n; ++i)
    r.closed_loop_eigenvalues(i) = {wr[static_cast<std::size_t>(i)],
                                    wi[static_cast<std::size_t>(i)]};
  const Eigen::MatrixXd& X = r.X;
  const Eigen::MatrixXd res = Q + A.transpose() * X + X * A - X * G * X;
  const double xn = X.norm();
  const double denom = Q.norm() + 2 * A.norm() * xn + G.norm() * xn * xn;
  r.residual = denom > 0 ? res.norm() / denom : res.norm();
  return r;
}

LqrResult lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
              const Eigen::MatrixXd& R) {
  if (B.rows() != A.rows())
    throw DimensionError("lqr: B has " + std::to_string(B.rows()) + " rows, expected " +
                         std::to_string(A.rows()) + " like A");
  if (R.rows() != B.cols() || R.cols() != B.cols())
    throw DimensionError("lqr: R is " + std::to_string(R.rows()) + "x" + std::to_string(R.cols()) +
                         ", expected " + std::to_string(B.cols()) + "x" + std::to_string(B.cols()) +
                         " (one row per input)");
  require_finite(B, "B");
  require_finite(R, "R");
  const Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (R + R.transpose()));
  if (llt.info() != Eigen::Success)
    throw InputError("lqr: R is not positive definite (the input weight must be R > 0)");
  const Eigen::MatrixXd RinvBt = llt.solve(B.transpose());
  LqrResult out;
  out.riccati = solve_care(A, B * RinvBt, Q);
  if (out.riccati.ok()) {
    out.K = RinvBt * out.riccati.X;
    require_finite_result(out.K, "LQR gain R^-1 B^T X", "K");
  } else
    out.K = Eigen::MatrixXd::Constant(B.cols(), A.rows(), std::nan(""));
  return out;
}

}  // namespace ase
