// Gradients of the H2/LQ cost and of the damping constraint against central finite differences,
// and the scalar plant whose H2 optimum is known in closed form.
#include "asekit/control/damping_constraint.hpp"
#include "asekit/control/h2_cost.hpp"
#include "oscillator_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using ase::H2Plant;

H2Plant oscillator() { return ase::test::two_mode_oscillator(); }

Eigen::MatrixXd gain0() {
  Eigen::MatrixXd K(2, 3);
  K << -0.3, -0.5, 0.1, 0.2, -0.1, -0.4;
  return K;
}

template <class F>
Eigen::MatrixXd central_difference(F f, const Eigen::MatrixXd& K, double h) {
  Eigen::MatrixXd g(K.rows(), K.cols());
  for (Eigen::Index j = 0; j < K.cols(); ++j)
    for (Eigen::Index i = 0; i < K.rows(); ++i) {
      Eigen::MatrixXd Kp = K, Km = K;
      Kp(i, j) += h;
      Km(i, j) -= h;
      g(i, j) = (f(Kp) - f(Km)) / (2 * h);
    }
  return g;
}

TEST(H2Gradient, MatchesCentralDifferences) {
  const H2Plant p = oscillator();
  const auto e = ase::evaluate_h2(p, gain0());
  ASSERT_TRUE(e.stable);
  const Eigen::MatrixXd fd = central_difference(
      [&](const Eigen::MatrixXd& K) { return ase::evaluate_h2(p, K, false).J; }, gain0(),
      1e-6);
  EXPECT_LT((e.dJ_dK - fd).norm(), 1e-6 * std::max(1.0, fd.norm())) << e.dJ_dK << "\n" << fd;
}

TEST(H2Gradient, LqCostGradientMatchesCentralDifferences) {
  const H2Plant o = oscillator();
  const H2Plant p =
      ase::lq_plant(o.A, o.B, Eigen::MatrixXd::Identity(4, 4),
                             Eigen::Matrix2d::Identity() * 0.5, Eigen::MatrixXd::Identity(4, 4));
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2, 4);
  K(0, 1) = -0.5;
  K(1, 3) = -0.2;
  const auto e = ase::evaluate_h2(p, K);
  const Eigen::MatrixXd fd = central_difference(
      [&](const Eigen::MatrixXd& X) { return ase::evaluate_h2(p, X, false).J; }, K, 1e-6);
  EXPECT_LT((e.dJ_dK - fd).norm(), 1e-6 * std::max(1.0, fd.norm()));
}

TEST(DampingGradient, KsEnvelopeMatchesCentralDifferences) {
  const H2Plant p = oscillator();
  ase::DampingRequirement req;
  req.zeta_min = 0.2;
  req.alpha = 0.3;
  req.omega_min = 0.5;
  req.rho = 20;
  const auto e = ase::evaluate_damping(p, gain0(), req);
  EXPECT_EQ(e.modes, 2);
  EXPECT_GE(e.ks, e.worst);
  EXPECT_LE(e.ks, e.worst + std::log(4.0) / req.rho + 1e-12);
  const Eigen::MatrixXd fd = central_difference(
      [&](const Eigen::MatrixXd& K) { return ase::evaluate_damping(p, K, req).ks; },
      gain0(), 1e-6);
  EXPECT_LT((e.dks_dK - fd).norm(), 1e-6 * std::max(1.0, fd.norm())) << e.dks_dK << "\n" << fd;
}

// x' = a x + b u + w, u = k x, J = E[q x^2 + r u^2]: J(k) = (q + r k^2) / (-2 (a + b k)).
// The optimum is the LQR gain k* = -b X / r with X = r (a + sqrt(a^2 + b^2 q / r)) / b^2,
// and J(k*) = X (white noise of unit intensity = LQ cost from unit initial covariance).
TEST(H2Scalar, AnalyticOptimumAndCost) {
  const double a = 0.5, b = 2.0, q = 3.0, r = 0.7;
  const auto p =
      ase::lq_plant(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                             Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, r),
                             Eigen::MatrixXd::Identity(1, 1));
  const double X = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
  const double kstar = -b * X / r;
  const auto e = ase::evaluate_h2(p, Eigen::MatrixXd::Constant(1, 1, kstar));
  EXPECT_NEAR(e.J, X, 1e-12 * X);
  EXPECT_NEAR(e.dJ_dK(0, 0), 0.0, 1e-12);
  const double k = -1.0;  // closed loop a + b k = -1.5
  const auto e1 = ase::evaluate_h2(p, Eigen::MatrixXd::Constant(1, 1, k));
  EXPECT_NEAR(e1.J, (q + r * k * k) / (-2 * (a + b * k)), 1e-12);
  EXPECT_FALSE(ase::evaluate_h2(p, Eigen::MatrixXd::Zero(1, 1)).stable);
}

}  // namespace
