#include "asekit/aero/detail/constrained_lsq.hpp"

namespace ase::detail {

std::optional<Eigen::MatrixXd> constrained_least_squares(const Eigen::MatrixXd& A,
                                                         const Eigen::MatrixXd& Y,
                                                         const Eigen::MatrixXd& C,
                                                         const Eigen::MatrixXd& Dc) {
  const Eigen::Index n = A.cols();
  // Relative rank threshold: columns are scaled to unit norm first, so 1e-10 means the
  // basis functions are numerically dependent (too few k for the lags, or coincident lags).
  constexpr double rank_tol = 1e-10;
  Eigen::MatrixXd x_p = Eigen::MatrixXd::Zero(n, Y.cols());
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n);
  if (C.rows() > 0) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qc(C.transpose());
    qc.setThreshold(rank_tol);
    if (qc.rank() < C.rows()) return std::nullopt;
    x_p = C.completeOrthogonalDecomposition().solve(Dc);
    const Eigen::MatrixXd Q = qc.householderQ();
    N = Q.rightCols(n - C.rows());
  }
  const Eigen::MatrixXd AN = A * N;
  if (AN.cols() == 0) return x_p;
  Eigen::VectorXd scale = AN.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < scale.size(); ++j)
    if (!(scale(j) > 0.0)) return std::nullopt;
  const Eigen::MatrixXd ANs = AN * scale.cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(ANs);
  qr.setThreshold(rank_tol);
  if (qr.rank() < ANs.cols()) return std::nullopt;
  const Eigen::MatrixXd z = scale.cwiseInverse().asDiagonal() * qr.solve(Y - A * x_p);
  return Eigen::MatrixXd(x_p + N * z);
}

}  // namespace ase::detail
