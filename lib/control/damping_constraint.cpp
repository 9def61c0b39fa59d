#include "asekit/control/damping_constraint.hpp"

#include "asekit/core/error.hpp"
#include "asekit/core/frequency_damping.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace ase {

DampingEvaluation evaluate_damping(const H2Plant& plant, const Eigen::MatrixXd& K,
                                   const DampingRequirement& req) {
  plant.check();
  if (K.rows() != plant.B.cols() || K.cols() != plant.C.rows())
    throw DimensionError("evaluate_damping: gain K size differs from inputs x outputs");
  const Eigen::MatrixXd Acl = plant.A + plant.B * K * plant.C;
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(Acl.cast<std::complex<double>>());
  const Eigen::MatrixXcd V = es.eigenvectors();
  const Eigen::MatrixXcd Winv = V.inverse();  // rows are left eigenvectors w^H with w^H v = 1
  const Eigen::MatrixXcd Bc = plant.B.cast<std::complex<double>>();
  const Eigen::MatrixXcd Cc = plant.C.cast<std::complex<double>>();

  std::vector<double> g;
  std::vector<Eigen::MatrixXd> dg;
  DampingEvaluation e;
  e.min_zeta = 1e300;
  e.max_real = -1e300;
  for (Eigen::Index k = 0; k < Acl.rows(); ++k) {
    const std::complex<double> lam = es.eigenvalues()(k);
    const double s = lam.real();
    // A real eigenvalue comes out of the complex solver with an imaginary part of either sign
    // at rounding level: snap it to 0 so it is counted once and consistently (a mode flipping in
    // and out of the KS sum would make the envelope discontinuous).
    const double w =
        std::abs(lam.imag()) <= 1e-10 * std::max(1.0, std::abs(lam)) ? 0.0 : lam.imag();
    if (w < 0 || w < req.omega_min || w > req.omega_max) continue;
    ++e.modes;
    // d lambda / dK_ij = (w^H B)_i (C v)_j
    const Eigen::MatrixXcd dlam = (Winv.row(k) * Bc).transpose() * (Cc * V.col(k)).transpose();
    const double r = std::abs(lam);
    const double zeta = r > 0 ? damping_ratio(lam) : 1.0;  // lambda = 0 constrains nothing
    e.min_zeta = std::min(e.min_zeta, zeta);
    e.max_real = std::max(e.max_real, s);
    if (req.use_zeta && r > 0) {
      // dzeta/dsigma = -omega^2/r^3, dzeta/domega = sigma omega / r^3
      const double dzs = -w * w / (r * r * r), dzw = s * w / (r * r * r);
      g.push_back(req.zeta_min - zeta);
      dg.push_back(-(dzs * dlam.real() + dzw * dlam.imag()));
    }
    if (req.use_alpha) {
      g.push_back(s + req.alpha);
      dg.push_back(dlam.real());
    }
  }
  if (g.empty())
    throw NumericalError(
        "evaluate_damping: plant '" + plant.name + "' has no closed-loop mode in the band [" +
        std::to_string(req.omega_min) + ", " +
        (req.omega_max > 1e299 ? std::string("inf") : std::to_string(req.omega_max)) + "] rad/s");
  double gmax = g[0];
  for (double v : g) gmax = std::max(gmax, v);
  double sum = 0;
  for (double v : g) sum += std::exp(req.rho * (v - gmax));
  e.worst = gmax;
  e.ks = gmax + std::log(sum) / req.rho;
  e.dks_dK = Eigen::MatrixXd::Zero(K.rows(), K.cols());
  for (std::size_t k = 0; k < g.size(); ++k)
    e.dks_dK += std::exp(req.rho * (g[k] - gmax)) / sum * dg[k];
  return e;
}

}  // namespace ase
