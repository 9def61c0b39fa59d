#include "asekit/linalg/lyapunov.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "asekit/core/error.hpp"
#include "slicot_example.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

// SLICOT reference example (../shared/data/slicot/SB03MD.dat/.res, SLICOT-Reference
// examples/TSB03MD.f): N DICO FACT JOB TRANA, then A and C row by row; the printed X has
// 4 decimals.
TEST(Lyapunov, SlicotReferenceExampleSB03MD) {
  const auto dat = test::shared_data_dir() / "slicot" / "SB03MD.dat";
  const auto res = test::shared_data_dir() / "slicot" / "SB03MD.res";
  ASE_REQUIRE_SHARED(dat);
  auto ts = test::read_slicot_dat(dat);
  const int n = std::stoi(ts.next());
  const std::string dico = ts.next(), fact = ts.next(), job = ts.next(), trana = ts.next();
  ASSERT_EQ(dico, "D");
  ASSERT_EQ(trana, "N");
  const Eigen::MatrixXd A = ts.matrix(n, n);
  const Eigen::MatrixXd C = ts.matrix(n, n);
  const auto xs = test::read_slicot_res_block(res, "solution matrix X");
  ASSERT_EQ(xs.size(), static_cast<std::size_t>(n * n));
  const auto scale = test::read_slicot_res_block(res, "Scaling factor");
  ASSERT_EQ(scale.size(), 1u);
  // SB03MD with TRANA = N solves A^T X A - X = C: our observability form with Q = -C.
  const auto r = solve_lyapunov(A, -C, LyapunovForm::observability, TimeBase::discrete,
                                {.estimate_separation = true});
  ASSERT_TRUE(r.ok()) << to_string(r.status);
  EXPECT_NEAR(r.scale, scale[0], 5e-5);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      EXPECT_NEAR(r.X(i, j), xs[static_cast<std::size_t>(i * n + j)], 5e-5);
  EXPECT_LT(r.residual, 1e-14);
  EXPECT_GT(r.separation, 0);
  EXPECT_GE(r.forward_error, 0);
}

TEST(Lyapunov, ScalarContinuousIsAnalytic) {
  // a x + x a + q = 0 -> x = -q / (2 a).
  Eigen::MatrixXd A(1, 1), Q(1, 1);
  A << -2.5;
  Q << 3.0;
  const auto r = solve_lyapunov(A, Q);
  ASSERT_TRUE(r.ok());
  EXPECT_DOUBLE_EQ(r.X(0, 0), 0.6);
}

TEST(Lyapunov, OscillatorVarianceBothForms) {
  // x'' + 2 zeta w x' + w^2 x = f with E[f f] = W delta: var x = W / (4 zeta w^3),
  // var x' = W / (4 zeta w), cov(x, x') = 0.
  const double w = 3.0, zeta = 0.05, W = 2.0;
  Eigen::MatrixXd A(2, 2), Q = Eigen::MatrixXd::Zero(2, 2);
  A << 0, 1, -w * w, -2 * zeta * w;
  Q(1, 1) = W;
  const auto c = solve_lyapunov(A, Q, LyapunovForm::controllability);
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c.X(0, 0), W / (4 * zeta * w * w * w), 1e-13);
  EXPECT_NEAR(c.X(1, 1), W / (4 * zeta * w), 1e-12);
  EXPECT_NEAR(c.X(0, 1), 0.0, 1e-13);
  // The observability form with A^T must give the same X.
  const Eigen::MatrixXd At = A.transpose();
  const auto o = solve_lyapunov(At, Q, LyapunovForm::observability);
  EXPECT_LT((o.X - c.X).norm(), 1e-12 * c.X.norm());
  EXPECT_LT(c.residual, 1e-14);
}

TEST(Lyapunov, RandomStableResidualAndSeparation) {
  std::srand(7);
  const int n = 40;
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
  A -= (A.eigenvalues().real().maxCoeff() + 0.5) * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 3);
  const Eigen::MatrixXd Q = B * B.transpose();
  const auto r = solve_lyapunov(A, Q, LyapunovForm::controllability, TimeBase::continuous,
                                {.estimate_separation = true});
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r.residual, 1e-13);
  EXPECT_GT(r.separation, 0);
  // X is a covariance: positive semidefinite.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(r.X);
  EXPECT_GT(es.eigenvalues().minCoeff(), -1e-10 * es.eigenvalues().maxCoeff());
}

TEST(Lyapunov, SingularOperatorIsFlagged) {
  // eigenvalues +1 and -1: lambda_1 + lambda_2 = 0, the operator is singular.
  Eigen::MatrixXd A(2, 2);
  A << 1, 0, 0, -1;
  const auto r = solve_lyapunov(A, Eigen::MatrixXd::Identity(2, 2));
  EXPECT_EQ(r.status, LyapunovStatus::perturbed);
}

TEST(Lyapunov, BadInputThrows) {
  EXPECT_THROW(solve_lyapunov(Eigen::MatrixXd(2, 3), Eigen::MatrixXd(2, 2)), DimensionError);
  EXPECT_THROW(solve_lyapunov(Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd(3, 3)),
               DimensionError);
  Eigen::MatrixXd A = -Eigen::MatrixXd::Identity(2, 2);
  A(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solve_lyapunov(A, Eigen::MatrixXd::Identity(2, 2)), InputError);
}

// Output covariance in the Schur basis against the full solve: P = C X C^T with
// A X + X A^T + B B^T = 0, on a random stable matrix with complex pairs (2 x 2 Schur blocks),
// and the analytic oscillator: x'' + 2 zeta w x' + w^2 x = w_noise gives var(x) = 1/(4 zeta w^3)
// and var(x') = 1/(4 zeta w).
TEST(OutputCovariance, EqualsCXCtOfTheFullSolve) {
  std::srand(17);
  const int n = 40;
  const Eigen::MatrixXd R = Eigen::MatrixXd::Random(n, n);
  const Eigen::MatrixXd A =
      R - (R.eigenvalues().real().maxCoeff() + 0.5) * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 2), C = Eigen::MatrixXd::Random(3, n);
  const auto full = solve_lyapunov(A, B * B.transpose());
  ASSERT_TRUE(full.ok());
  const Eigen::MatrixXd expected = C * full.X * C.transpose();
  const auto r = output_covariance(A, B, C);
  ASSERT_TRUE(r.ok());
  EXPECT_LT((r.P - expected).norm(), 1e-10 * expected.norm());
  EXPECT_LT(r.residual, 1e-13);
  EXPECT_EQ(r.eigenvalues.size(), n);
  EXPECT_NEAR(r.eigenvalues.real().maxCoeff(), -0.5, 1e-9);

  const double w = 3.0, zeta = 0.05;
  Eigen::MatrixXd Ao(2, 2), Bo(2, 1);
  Ao << 0.0, 1.0, -w * w, -2.0 * zeta * w;
  Bo << 0.0, 1.0;
  const auto o = output_covariance(Ao, Bo, Eigen::MatrixXd::Identity(2, 2));
  EXPECT_NEAR(o.P(0, 0), 1.0 / (4.0 * zeta * w * w * w), 1e-13);
  EXPECT_NEAR(o.P(1, 1), 1.0 / (4.0 * zeta * w), 1e-12);
  EXPECT_NEAR(o.P(0, 1), 0.0, 1e-13);
  EXPECT_THROW(output_covariance(Ao, Eigen::MatrixXd::Ones(3, 1), Bo.transpose()), DimensionError);
}

}  // namespace
}  // namespace ase
