#include "asekit/linalg/riccati.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "asekit/core/error.hpp"
#include "slicot_example.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

// SLICOT reference example (../shared/data/slicot/SB02MD.dat/.res, SLICOT-Reference
// examples/TSB02MD.f): N DICO HINV UPLO SCAL SORT, then A, Q, G row by row; printed RCOND
// (2 decimals) and X (4 decimals).
TEST(Riccati, SlicotReferenceExampleSB02MD) {
  const auto dat = test::shared_data_dir() / "slicot" / "SB02MD.dat";
  const auto res = test::shared_data_dir() / "slicot" / "SB02MD.res";
  ASE_REQUIRE_SHARED(dat);
  auto ts = test::read_slicot_dat(dat);
  const int n = std::stoi(ts.next());
  ASSERT_EQ(ts.next(), "C");
  for (int i = 0; i < 4; ++i) ts.next();  // HINV UPLO SCAL SORT
  const Eigen::MatrixXd A = ts.matrix(n, n);
  const Eigen::MatrixXd Q = ts.matrix(n, n);
  const Eigen::MatrixXd G = ts.matrix(n, n);
  const auto xs = test::read_slicot_res_block(res, "solution matrix X");
  ASSERT_EQ(xs.size(), static_cast<std::size_t>(n * n));
  const auto rc = test::read_slicot_res_block(res, "RCOND");
  ASSERT_EQ(rc.size(), 1u);
  const auto r = solve_care(A, G, Q, /*scaling=*/false);  // the example's SCAL = N
  ASSERT_TRUE(r.ok()) << to_string(r.status);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      EXPECT_NEAR(r.X(i, j), xs[static_cast<std::size_t>(i * n + j)], 5e-5);
  EXPECT_NEAR(r.rcond, rc[0], 0.005);
  // Scaling changes the conditioning estimate, not the solution.
  const auto scaled = solve_care(A, G, Q);
  EXPECT_LT((scaled.X - r.X).norm(), 1e-13);
  EXPECT_LT(r.residual, 1e-14);
  for (int i = 0; i < n; ++i) EXPECT_LT(r.closed_loop_eigenvalues(i).real(), 0);
}

TEST(Riccati, ScalarLqrIsAnalytic) {
  // x' = a x + b u, cost q x^2 + r u^2: X = r (a + sqrt(a^2 + b^2 q / r)) / b^2.
  const double a = 0.7, b = 2.0, q = 3.0, rr = 0.5;
  Eigen::MatrixXd A(1, 1), B(1, 1), Q(1, 1), R(1, 1);
  A << a;
  B << b;
  Q << q;
  R << rr;
  const auto out = lqr(A, B, Q, R);
  ASSERT_TRUE(out.riccati.ok());
  const double X = rr * (a + std::sqrt(a * a + b * b * q / rr)) / (b * b);
  EXPECT_NEAR(out.riccati.X(0, 0), X, 1e-13);
  EXPECT_NEAR(out.K(0, 0), b * X / rr, 1e-12);
  EXPECT_NEAR(out.riccati.closed_loop_eigenvalues(0).real(), a - b * b * X / rr, 1e-12);
}

TEST(Riccati, DoubleIntegratorLqrClosesStably) {
  // x'' = u with Q = I, R = 1: K = [1, sqrt(3)] (classical result).
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const auto out = lqr(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1));
  ASSERT_TRUE(out.riccati.ok());
  EXPECT_NEAR(out.K(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(out.K(0, 1), std::sqrt(3.0), 1e-12);
  const Eigen::MatrixXd Acl = A - B * out.K;
  EXPECT_LT(Acl.eigenvalues().real().maxCoeff(), 0);
}

TEST(Riccati, UnstabilizablePairIsReported) {
  // An unstable mode with no input: no stabilizing solution.
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 0, 1;
  const auto out = lqr(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1));
  EXPECT_FALSE(out.riccati.ok());
}

TEST(Riccati, BadInputThrows) {
  Eigen::MatrixXd A = -Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW(solve_care(A, Eigen::MatrixXd(3, 3), A), DimensionError);
  EXPECT_THROW(lqr(A, Eigen::MatrixXd::Ones(2, 1), A, -Eigen::MatrixXd::Identity(1, 1)),
               InputError);
}

}  // namespace
}  // namespace ase
