// The balancing machinery shared by single-model and common-basis truncation: SB03OU Gramian
// factors (with the flipped controllability solve), the balancing projection, and the whole
// truncation compared with SLICOT AB09MD (the routine it restructures).
#include "asekit/reduce/balancing_projection.hpp"

#include <gtest/gtest.h>

#include "asekit/linalg/slicot_gramian.hpp"
#include "asekit/reduce/balanced.hpp"
#include "reduce_test_models.hpp"

namespace ase {
namespace {

// The factors solve the two Lyapunov equations (residual relative to the terms).
TEST(GramianFactors, SolveBothLyapunovEquationsOnTheSchurForm) {
  const StateSpace sys = test::random_stable(13, 2, 3, 17);
  const auto split = tb01kd_unstable_first(sys.A(), sys.B(), sys.C(), -1e-6);
  ASSERT_TRUE(split.status.ok());
  ASSERT_EQ(split.num_unstable, 0);
  // TB01KD with an empty unstable block is an orthogonal Schur transformation.
  EXPECT_LT((split.U.transpose() * split.U - Matrix::Identity(13, 13)).norm(), 1e-13);
  const auto g = gramian_factors_schur(split.A, split.B, split.C);
  ASSERT_TRUE(g.status.ok()) << g.status.message;
  EXPECT_LT(g.S.triangularView<Eigen::StrictlyLower>().toDenseMatrix().norm(), 1e-300);
  EXPECT_LT(g.R.triangularView<Eigen::StrictlyLower>().toDenseMatrix().norm(), 1e-300);
  const Matrix& A = split.A;
  const Matrix P = g.S * g.S.transpose(), Q = g.R.transpose() * g.R;
  const Matrix BB = split.B * split.B.transpose(), CC = split.C.transpose() * split.C;
  EXPECT_LT((A * P + P * A.transpose() + BB).norm(), 1e-13 * (2 * A.norm() * P.norm() + BB.norm()));
  EXPECT_LT((A.transpose() * Q + Q * A + CC).norm(), 1e-13 * (2 * A.norm() * Q.norm() + CC.norm()));
}

TEST(GramianFactors, UnstableMatrixIsReported) {
  Matrix A(2, 2);
  A << 0.5, 1.0, 0.0, -1.0;
  const auto g = gramian_factors_schur(A, Matrix::Ones(2, 1), Matrix::Ones(1, 2));
  EXPECT_FALSE(g.status.ok());
  EXPECT_NE(g.status.message.find("not stable"), std::string::npos) << g.status.message;
}

// Tl Tr = I for both variants; the square-root variant balances: the reduced Gramians
// (Tl P Tl^T and Tr^T Q Tr) both equal diag(sigma_1..sigma_r). Both the leading-vector SVD
// (r <= n/2) and the full SVD (r > n/2) are exercised.
TEST(BalancingProjection, BiorthogonalAndBalanced) {
  const StateSpace sys = test::random_stable(12, 2, 2, 29);
  const auto split = tb01kd_unstable_first(sys.A(), sys.B(), sys.C(), -1e-6);
  const auto g = gramian_factors_schur(split.A, split.B, split.C);
  const Matrix P = g.S * g.S.transpose(), Q = g.R.transpose() * g.R;
  for (int r : {3, 6, 9}) {
    OrderSelection sel;
    sel.order = r;
    for (auto bal : {Balancing::square_root, Balancing::balancing_free}) {
      const auto p = balancing_projection(g.S, g.R, sel, bal);
      ASSERT_EQ(p.order, r);
      ASSERT_EQ(p.Tr.cols(), r);
      EXPECT_LT((p.Tl * p.Tr - Matrix::Identity(r, r)).norm(), 1e-10) << r;
      if (bal == Balancing::square_root) {
        const Matrix Sigma = p.hsv.head(r).asDiagonal();
        EXPECT_LT((p.Tl * P * p.Tl.transpose() - Sigma).norm(), 1e-10 * p.hsv(0)) << r;
        EXPECT_LT((p.Tr.transpose() * Q * p.Tr - Sigma).norm(), 1e-10 * p.hsv(0)) << r;
      }
    }
  }
  // Hankel singular values: sqrt of the eigenvalues of P Q.
  OrderSelection sel;
  sel.tolerance = 1e-3;
  const auto p = balancing_projection(g.S, g.R, sel, Balancing::balancing_free);
  Eigen::EigenSolver<Matrix> es(P * Q);
  std::vector<double> lam;
  for (auto l : es.eigenvalues()) lam.push_back(std::sqrt(l.real()));
  std::sort(lam.rbegin(), lam.rend());
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(p.hsv(k), lam[static_cast<size_t>(k)], 1e-9 * lam[0]);
  EXPECT_EQ(p.order, static_cast<int>((p.hsv.array() > 1e-3).count()));
}

// The restructured truncation gives AB09MD's Hankel singular values and transfer function, on
// a model with an unstable pair (kept exactly), for both variants and several orders.
TEST(BalancedTruncation, MatchesSlicotAB09MD) {
  const StateSpace st = test::random_stable(14, 2, 3, 41);
  Matrix A = Matrix::Zero(16, 16);
  A.topLeftCorner(14, 14) = st.A();
  A(14, 14) = A(15, 15) = 0.1;
  A(14, 15) = 4.0;
  A(15, 14) = -4.0;
  Matrix T = Matrix::Identity(16, 16);
  for (int i = 0; i < 16; ++i) T(i, (i + 5) % 16) += 0.4;
  Matrix B = Matrix::Ones(16, 2), C = Matrix::Ones(3, 16);
  B.topRows(14) = st.B();
  C.leftCols(14) = st.C();
  const StateSpace sys =
      StateSpace::without_disturbances(T * A * T.inverse(), T * B, C * T.inverse(), st.D());
  for (auto bal : {Balancing::square_root, Balancing::balancing_free})
    for (int r : {3, 6, 10, 13}) {
      BalancedOptions o;
      o.balancing = bal;
      o.order = r;
      const auto ours = balanced_reduce(sys, o);
      Ab09Request req;
      req.balancing = bal;
      req.order = r;
      req.alpha = ours.alpha;
      const auto ref = ab09md(sys.A(), sys.B(), sys.C(), req);
      ASSERT_TRUE(ref.status.ok()) << ref.status.message;
      ASSERT_EQ(ref.order, r);
      ASSERT_EQ(ref.num_unstable, ours.num_unstable);
      EXPECT_LT((ref.hsv - ours.hsv).norm(), 1e-12 * ref.hsv(0));
      const StateSpace refm = StateSpace::without_disturbances(ref.A, ref.B, ref.C, st.D());
      for (double w : {0.0, 0.3, 1.0, 3.9, 12.0, 80.0}) {
        const ComplexMatrix g1 = test::tf_at(refm, {0.0, w}),
                            g2 = test::tf_at(ours.model, {0.0, w});
        EXPECT_LT((g1 - g2).norm(), 1e-9 * g1.norm()) << "r = " << r << ", w = " << w;
      }
    }
}

// TB01ID scaling (--equilibrate) is a state similarity: on a badly scaled model it leaves the
// Hankel singular values and the reduced transfer function unchanged (and matches AB09MD with
// EQUIL = 'S').
TEST(BalancedTruncation, EquilibrationIsASimilarity) {
  const StateSpace s = test::random_stable(10, 2, 2, 53);
  Vector d(10);
  for (int i = 0; i < 10; ++i) d(i) = std::pow(10.0, i - 5);  // states scaled 1e-5 .. 1e4
  const Matrix T = d.asDiagonal(), Ti = d.cwiseInverse().asDiagonal();
  const StateSpace bad =
      StateSpace::without_disturbances(T * s.A() * Ti, T * s.B(), s.C() * Ti, s.D());
  BalancedOptions o;
  o.order = 4;
  const auto plain = balanced_reduce(s, o);
  o.equilibrate = true;
  const auto eq = balanced_reduce(bad, o);
  EXPECT_LT((plain.hsv - eq.hsv).norm(), 1e-9 * plain.hsv(0));
  Ab09Request req;
  req.order = 4;
  req.equilibrate = true;
  req.alpha = eq.alpha;
  const auto ref = ab09md(bad.A(), bad.B(), bad.C(), req);
  ASSERT_TRUE(ref.status.ok());
  const StateSpace refm = StateSpace::without_disturbances(ref.A, ref.B, ref.C, s.D());
  for (double w : {0.0, 0.7, 2.0, 9.0, 40.0}) {
    const ComplexMatrix g = test::tf_at(plain.model, {0.0, w});
    EXPECT_LT((g - test::tf_at(eq.model, {0.0, w})).norm(), 1e-8 * g.norm()) << w;
    EXPECT_LT((g - test::tf_at(refm, {0.0, w})).norm(), 1e-8 * g.norm()) << w;
  }
}

}  // namespace
}  // namespace ase
