#include "asekit/control/h2_cost.hpp"

#include "asekit/core/error.hpp"
#include "asekit/linalg/lyapunov.hpp"

#include <cmath>
#include <limits>

namespace ase {

namespace {
void expect(const Eigen::MatrixXd& M, Eigen::Index r, Eigen::Index c, const std::string& what,
            const std::string& plant) {
  if (M.rows() != r || M.cols() != c)
    throw DimensionError("H2 plant '" + plant + "': " + what + " is " + std::to_string(M.rows()) +
                         "x" + std::to_string(M.cols()) + ", expected " + std::to_string(r) + "x" +
                         std::to_string(c));
}
}  // namespace

void H2Plant::check() const {
  const auto nx = A.rows(), nu = B.cols(), ny = C.rows(), nw = G.cols(), nz = Cz.rows();
  expect(A, nx, nx, "A", name);
  expect(B, nx, nu, "B", name);
  expect(C, ny, nx, "C", name);
  expect(G, nx, nw, "G", name);
  expect(W, nw, nw, "W", name);
  expect(Cz, nz, nx, "Cz", name);
  expect(Dz, nz, nu, "Dz", name);
  expect(Wz, nz, nz, "Wz", name);
  const auto nr = rms_limits.size();
  if (nr > 0 || Cr.size() > 0 || Dr.size() > 0) {
    expect(Cr, nr, nx, "Cr", name);
    expect(Dr, nr, nu, "Dr", name);
    if (!rms_names.empty() && static_cast<Eigen::Index>(rms_names.size()) != nr)
      throw DimensionError("H2 plant '" + name + "': " + std::to_string(rms_names.size()) +
                           " RMS names for " + std::to_string(nr) + " limits");
  }
}

H2Plant lq_plant(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                 const Eigen::MatrixXd& R, const Eigen::MatrixXd& X0) {
  const auto nx = A.rows(), nu = B.cols();
  H2Plant p;
  p.name = "lq";
  p.A = A;
  p.B = B;
  p.C = Eigen::MatrixXd::Identity(nx, nx);
  p.G = Eigen::MatrixXd::Identity(nx, nx);
  p.W = X0;
  p.Cz = Eigen::MatrixXd::Zero(nx + nu, nx);
  p.Cz.topRows(nx).setIdentity();
  p.Dz = Eigen::MatrixXd::Zero(nx + nu, nu);
  p.Dz.bottomRows(nu).setIdentity();
  p.Wz = Eigen::MatrixXd::Zero(nx + nu, nx + nu);
  p.Wz.topLeftCorner(nx, nx) = Q;
  p.Wz.bottomRightCorner(nu, nu) = R;
  p.check();
  return p;
}

H2Evaluation evaluate_h2(const H2Plant& plant, const Eigen::MatrixXd& K, bool gradient) {
  plant.check();
  expect(K, plant.B.cols(), plant.C.rows(), "gain K", plant.name);
  const Eigen::MatrixXd Acl = plant.A + plant.B * K * plant.C;
  const Eigen::MatrixXd Ccl = plant.Cz + plant.Dz * K * plant.C;
  H2Evaluation e;
  const Eigen::VectorXcd lambda = Acl.eigenvalues();
  e.max_real = lambda.size() ? lambda.real().maxCoeff() : -std::numeric_limits<double>::infinity();
  e.stable = e.max_real < 0;
  if (!e.stable) {
    e.J = std::numeric_limits<double>::infinity();
    return e;
  }
  const Eigen::MatrixXd GWG = plant.G * plant.W * plant.G.transpose();
  e.P = solve_lyapunov(Acl, GWG).X;
  const Eigen::MatrixXd WzC = plant.Wz * Ccl;
  e.J = (Ccl.transpose() * WzC * e.P).trace();
  // Next to the stability boundary the Lyapunov solution loses its sign (P indefinite): a
  // negative or non-finite cost is the unstable side, not an improvement.
  if (!std::isfinite(e.J) || e.J < 0) {
    e.stable = false;
    e.J = std::numeric_limits<double>::infinity();
    return e;
  }
  if (gradient) {
    const Eigen::MatrixXd Q = Ccl.transpose() * WzC;
    const Eigen::MatrixXd L = solve_lyapunov(Acl, Q, LyapunovForm::observability).X;
    e.dJ_dK =
        2.0 * (plant.B.transpose() * L + plant.Dz.transpose() * WzC) * e.P * plant.C.transpose();
  }
  return e;
}

}  // namespace ase

namespace ase {

RmsEvaluation evaluate_rms_limits(const H2Plant& plant, const Eigen::MatrixXd& K,
                                  const Eigen::MatrixXd& P, bool gradient) {
  expect(K, plant.B.cols(), plant.C.rows(), "gain K", plant.name);
  expect(P, plant.A.rows(), plant.A.rows(), "covariance P", plant.name);
  const auto nr = plant.rms_limits.size();
  RmsEvaluation e;
  e.rms.resize(nr);
  e.g.resize(nr);
  if (nr == 0) return e;
  const Eigen::MatrixXd Acl = plant.A + plant.B * K * plant.C;
  const Eigen::MatrixXd Crl = plant.Cr + plant.Dr * K * plant.C;
  for (Eigen::Index i = 0; i < nr; ++i) {
    const double lim = plant.rms_limits(i);
    if (!(lim > 0))
      throw InputError("H2 plant '" + plant.name + "': RMS limit " + std::to_string(i) + " is " +
                       std::to_string(lim) + ", expected > 0");
    const Eigen::RowVectorXd c = Crl.row(i);
    const double var = (c * P * c.transpose())(0, 0);
    e.rms(i) = std::sqrt(std::max(var, 0.0));
    e.g(i) = var / (lim * lim) - 1;
    if (gradient) {
      const Eigen::MatrixXd Q = c.transpose() * c;
      const Eigen::MatrixXd L =
          solve_lyapunov(Acl, Q, LyapunovForm::observability).X;
      e.dg_dK.push_back(2.0 * (plant.B.transpose() * L + plant.Dr.row(i).transpose() * c) * P *
                        plant.C.transpose() / (lim * lim));
    }
  }
  return e;
}

}  // namespace ase
